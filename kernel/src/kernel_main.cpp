// The kernel process: the clock of a run. Everything but flag parsing is in KernelNode.
#include <iostream>

#include "fais/core/log.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/kernel/kernel_node.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"kernel: the clock, perception, command checks, movement, comms and score of a run", "kernel"};
  fais::kernel::KernelNodeOptions options;
  std::string mode = "lockstep";
  fais::transport::NodeFlags flags;
  app.add_option("--map", options.map_dir, "map folder, for its config (the map itself comes from the gis)")->required();
  app.add_option("--cycles", options.cycles, "cycles to run (default: kernel.timesteps)")->check(CLI::PositiveNumber);
  app.add_option("--seed", options.seed, "random seed (default: the map's random.seed)");
  app.add_option("--mode", mode, "lockstep or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--think-time", options.think_time_ms, "command deadline per cycle, ms (default: kernel.agents.think-time)")
      ->check(CLI::PositiveNumber);
  app.add_option("--start-timeout", options.start_timeout_ms, "ms to wait for every agent (default: kernel.startup.connect-time)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--simulators", options.simulators, "simulators to wait for before the first cycle");
  app.add_option("--expect-agents", options.expected_agents, "agents to wait for before the first cycle (default: all)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--record", options.record_file, "the run record to create (SQLite)");
  app.add_option("--summary", options.summary_file, "summary.json to write at the end");
  app.add_option("--closures", options.closures_file, "a cfg file with fais.traffic.closures");
  app.add_option("--simulator-rejoin", options.simulator_rejoin_ms,
                 "lockstep: ms a cycle waits for a gone simulator to join again (default 60000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--config", options.config_files, "cfg files merged over the map's config, in order (fais run writes its --noise here)")
      ->check(CLI::ExistingFile);
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    options.mode = fais::kernel::parse_mode(mode);
    auto log = fais::make_process_logger("kernel", flags.log_level);
    if (flags.start_by_ms > 0) options.start_by = flags.start_deadline({});
    fais::transport::Participant participant(flags.participant("kernel"));
    fais::kernel::KernelNode node(participant, std::move(options), stop, log);
    const int code = node.run();
    if (const std::string drops = flags.report_drops(participant); !drops.empty()) std::cout << drops << std::endl;
    return code;
  });
}
