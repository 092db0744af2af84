// fais_run: `./fais run`. Everything but flag parsing is in fais::launch::run_system.
#include <iostream>

#include "fais/core/stop_signal.hpp"
#include "fais/launch/run.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"fais run: a whole FAIS simulation, each process on its own, over DDS on this machine", "fais run"};
  fais::launch::RunOptions options;
  std::filesystem::path root = ".";
  fais::transport::NodeFlags flags;
  app.add_option("--root", root, "the FAIS source tree (set by ./fais)");
  app.add_option("--map", options.map_dir, "map folder (default: the bundled kobe)");
  app.add_option("--scenario", options.scenario, "a scenario file instead of the map's map/scenario.xml")->check(CLI::ExistingFile);
  app.add_option("--runs", options.runs_dir, "where run folders go (default: runs/ in the source tree)");
  app.add_option("--seed", options.seed, "random seed (default: the map's random.seed)");
  app.add_option("--cycles", options.cycles, "cycles to run (default: kernel.timesteps)")->check(CLI::PositiveNumber);
  app.add_option("--mode", options.mode, "lockstep (default) or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    if (options.map_dir.empty()) options.map_dir = root / "maps" / "kobe";
    if (app.count("--runs") == 0) options.runs_dir = root / "runs";
    options.cache_dir = root / ".cache" / "view_factors";
    if (app.count("--qos") > 0) options.qos_file = flags.qos;
    options.domain = flags.domain;
    options.log_level = flags.log_level;
    return fais::launch::run_system(options, stop, std::cout);
  });
}
