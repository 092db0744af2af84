// The gis process: load a map folder and serve it over DDS until SIGINT/SIGTERM.
#include <spdlog/spdlog.h>

#include "fais/core/log.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/gis/gis_node.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });  // before any DDS thread exists
  CLI::App app{"gis: serves a RoboCup Rescue map folder and its scenario over DDS", "gis"};
  std::filesystem::path map_dir;
  fais::transport::NodeFlags flags;
  fais::gis::LoadOptions load;
  app.add_option("--map", map_dir, "map folder (map/map.gml, map/scenario.xml, config/)")->required();
  app.add_option("--scenario", load.scenario, "a scenario file instead of the folder's map/scenario.xml");
  app.add_option("--seed", load.seed, "the map's random.seed for this run (floors and materials are drawn from it)");
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    auto log = fais::make_process_logger("gis", flags.log_level);
    load.notes = [&](const std::string& note) { log->info("{}", note); };
    load.warnings = [&](const std::string& warning) { log->warn("{}", warning); };
    fais::World world = fais::gis::load_map_folder(map_dir, load);
    fais::transport::Participant participant(flags.participant("gis"));
    fais::gis::GisNode node(participant, std::move(world), stop, log);
    const int code = node.run();
    if (const std::string drops = flags.report_drops(participant); !drops.empty()) log->info("{}", drops);
    return code;
  });
}
