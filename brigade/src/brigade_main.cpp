// brigade: one FAIS fire brigade (the paper's three layers, fais/brigade/brigade.hpp) as its own
// process. It joins the kernel, and each cycle turns its sense into a decision and a command,
// saying what it found within the map's message budget. At the end it writes a JSON report: the
// plans it followed, the core rules that fired, the messages it could not decode.
#include <sys/resource.h>

#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "fais/agent/session.hpp"
#include "fais/agent/think_times.hpp"
#include "fais/brigade/brigade.hpp"
#include "fais/brigade/brigade_node.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/teams/teams.hpp"
#include "fais/transport/node_flags.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

using fais::agent::kSubscribeUntilCycle;
using fais::agent::ThinkTimes;
using fais::agent::thread_cpu_ms;

int brigade_main(int argc, char** argv, fais::agent::Preloaded* preloaded) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"brigade: one FAIS fire brigade (heuristic, decision and core layers)", "brigade"};
  fais::transport::NodeFlags flags;
  int wanted = -1;
  std::filesystem::path map_dir;
  std::optional<std::uint64_t> seed;
  std::filesystem::path report_file;
  int timeout_s = 120;
  std::string strategy = "fais";
  app.add_option("--strategy", strategy, "the team whose brigade this is (fais/teams: " + fais::teams::names_text(fais::teams::names(true)) + ")")
      ->check(CLI::IsMember(fais::teams::names(true)));
  bool with_station = false;
  std::filesystem::path station_config_file;
  app.add_option("--station-config", station_config_file,
                 "the station's settings (station/station.cfg), for its own assignment when there is no station")
      ->check(CLI::ExistingFile);
  std::vector<std::string> without;
  app.add_option("--without", without, "switch a module of its own assignment off (when there is no station): traffic, critical");
  app.add_flag("--with-station", with_station, "a FAIS station runs: it keeps its share of the radio (fais.station.radio-share)");
  app.add_option("--want", wanted, "agent id to ask for (default: any free fire brigade)");
  app.add_option("--map", map_dir, "the run's map folder: its config (extinguishing, tank, comms)")->required();
  app.add_option("--seed", seed, "the run's seed");
  app.add_option("--report", report_file, "JSON report written at the end");
  app.add_option("--timeout", timeout_s, "seconds without a sense before giving up");
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    const fais::Config config = fais::gis::load_map_config(map_dir, seed);
    fais::transport::ParticipantOptions participant_options = flags.participant("brigade");
    participant_options.kernel_only = preloaded != nullptr;  // forked: the map is here already
    fais::transport::Participant participant(participant_options);
    fais::agent::Session session(participant, "brigade", wanted);
    const fais::agent::Joined joined = fais::agent::start_agent(participant, session, preloaded, fais::msg::AGENT_KIND_FIRE_BRIGADE, "brigade",
                                                                flags.start_deadline(60s), [&] { return stop.stopped(); });
    const fais::World& world = joined.world;
    const fais::EntityId me = joined.me;
    const fais::RoadGraph graph = fais::agent::take_road_graph(preloaded, world);
    std::cout << "brigade: controls agent " << me << std::endl;

    const fais::Config station_config = station_config_file.empty() ? fais::Config{} : fais::Config::load(station_config_file);
    fais::brigade::BrigadeConfig brigade_config = fais::brigade::BrigadeConfig::from(config, station_config);
    brigade_config.team = *fais::teams::named(strategy, "--strategy").brigade;
    fais::station::switch_off(brigade_config.local_missions, without, false);
    fais::brigade::Brigade brigade(world, graph, me, brigade_config);
    const fais::brigade::Channels channels =
        fais::agent::channels_from(config, fais::agent::radio_share(config, world, with_station, false));
    std::map<std::string, int> plans;
    // What it headed for, each time its plan or target changed: the viewer draws missions from it
    // (the kernel's record has the commands, not the station's orders inside the messages).
    nlohmann::json targets = nlohmann::json::array();
    std::pair<fais::brigade::Plan, fais::EntityId> last_target{fais::brigade::Plan::kRest, fais::kNoEntity};
    int senses = 0;
    ThinkTimes think_wall;
    ThinkTimes think_cpu;
    session.each_sense([&] { return stop.stopped(); }, std::chrono::seconds(timeout_s), [&](const fais::msg::AgentSense& wire) {
        ++senses;
        const auto t0 = Clock::now();
        const double cpu0 = thread_cpu_ms();
        const fais::agent::Sense sense = fais::agent::from_wire(wire);
        const fais::brigade::Decision decision = brigade.think(sense);
        const auto command = fais::brigade::to_command(me, sense.cycle, decision, brigade.feedback(decision), channels,
                                                       sense.cycle <= kSubscribeUntilCycle);
        think_wall.add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count(), sense.cycle);
        think_cpu.add(thread_cpu_ms() - cpu0, sense.cycle);
        session.send(command);
        ++plans[std::string(fais::brigade::to_string(decision.plan))];
        if (std::pair(decision.plan, decision.target) != last_target) {
          last_target = {decision.plan, decision.target};
          targets.push_back({{"cycle", sense.cycle}, {"plan", fais::brigade::to_string(decision.plan)}, {"target", decision.target}});
        }
        for (const auto& rule : decision.rules) std::cout << "brigade: cycle " << sense.cycle << ": core rule " << rule << std::endl;
    });
    nlohmann::json report;
    report["agent"] = me;
    report["strategy"] = strategy;
    report["senses"] = senses;
    report["plans"] = plans;
    report["targets"] = targets;
    report["rules"] = brigade.rule_counts();
    report["messages_decoded"] = brigade.beliefs().messages_decoded();
    report["messages_dropped"] = brigade.beliefs().messages_dropped();
    report["think_ms"] = think_wall.to_json();
    report["think_cpu_ms"] = think_cpu.to_json();
    report["foreign_senses"] = session.foreign_senses();
    if (!report_file.empty()) std::ofstream(report_file) << report.dump(2) << "\n";
    std::cout << "brigade: " << senses << " senses, rules " << nlohmann::json(brigade.rule_counts()).dump() << ", "
              << brigade.beliefs().messages_dropped() << " messages dropped\n";
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--fork-server") return fais::agent::serve_agent_forks(argc, argv, "brigade", brigade_main);
  return brigade_main(argc, argv, nullptr);
}
