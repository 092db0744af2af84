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
  app.add_option("--agents", options.agents, "scripted brigades to run: the scenario's first N fire brigades (default 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--remote", options.remote, "process groups started elsewhere with `fais node`: firesim, agents")
      ->delimiter(',');
  app.add_option("--noise", options.noise,
                 "channel noise: FAILURE/DROPOUT on every channel (e.g. 0.2/0.2) or CH=FAILURE/DROPOUT; repeatable");
  app.add_option("--drop", options.drops,
                 "transport loss: [GROUP=]PERCENT of DATA dropped on send by gis, kernel, firesim or agents (default agents); repeatable");
  app.add_option("--kill", options.kills, "PROCESS@CYCLE[+DELAY]: SIGKILL firesim or agent_<id> as CYCLE begins, restart after DELAY (default 2s)");
  app.add_option("--qos", flags.qos, "Fast DDS XML profile file (default: loopback only)")->check(CLI::ExistingFile);
  app.add_option("--domain", flags.domain, "DDS domain id of the run (default: $FAIS_DOMAIN, else 1 + pid % 200)")
      ->check(CLI::Range(0, 232));
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error or off");
  app.add_flag("--udp-only", options.udp_only, "every process leaves shared memory out (for tshark, which sees only UDP)");
  app.add_option("--discovery-server", options.discovery_server,
                 "ADDRESS:PORT of a Fast DDS discovery server every process discovers through");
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
