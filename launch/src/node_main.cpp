// fais_node: `./fais node`. Everything but flag parsing is in fais::launch::run_node.
#include <iostream>

#include "fais/core/stop_signal.hpp"
#include "fais/launch/node.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"fais node: start firesim and/or scripted agents here for a run started elsewhere (fais run --remote)", "fais node"};
  fais::launch::NodeOptions options;
  std::filesystem::path root = ".";
  fais::transport::NodeFlags flags;
  app.add_option("--root", root, "the FAIS source tree (set by ./fais)");
  app.add_option("--map", options.map_dir, "the run's map folder (a copy on this host)")->required();
  app.add_option("--scenario", options.scenario, "the run's scenario file, if it has one")->check(CLI::ExistingFile);
  app.add_option("--runs", options.runs_dir, "where node folders go (default: runs/ in the source tree)");
  app.add_option("--seed", options.seed, "the run's --seed (default: the map's random.seed)");
  app.add_option("--cycles", options.cycles, "the run's --cycles (recorded only)")->check(CLI::PositiveNumber);
  app.add_option("--mode", options.mode, "the run's --mode (recorded only)")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--agents", options.agents, "the run's --agents N: its scripted brigades are the scenario's first N")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--drop", options.drops, "the run's --drop specs: [GROUP=]PERCENT; repeatable");
  app.add_option("--qos", flags.qos, "Fast DDS XML profile file (default: loopback only; across hosts: launch/qos/lan.xml)")
      ->check(CLI::ExistingFile);
  app.add_option("--domain", flags.domain, "the run's DDS domain id (fais run prints it; default: $FAIS_DOMAIN)")->check(CLI::Range(0, 232));
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error or off");
  app.add_flag("--udp-only", options.udp_only, "every process leaves shared memory out");
  app.add_option("--discovery-server", options.discovery_server, "ADDRESS:PORT of the run's Fast DDS discovery server");
  app.add_option("processes", options.processes, "what to start here: firesim, agents (all the run's scripted brigades), agent_<id>")
      ->required();
  return fais::transport::guarded_main(app, argc, argv, [&] {
    if (app.count("--runs") == 0) options.runs_dir = root / "runs";
    options.cache_dir = root / ".cache" / "view_factors";
    if (app.count("--qos") > 0) options.qos_file = flags.qos;
    options.domain = flags.domain;
    options.log_level = flags.log_level;
    return fais::launch::run_node(options, stop, std::cout);
  });
}
