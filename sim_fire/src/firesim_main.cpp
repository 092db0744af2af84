// firesim: the fire simulator process, or with --standalone the model alone (no DDS): it runs
// the scenario's fires with no brigades and prints (or writes as CSV) burning count, burnt area
// and score per cycle. Everything else is in the libraries.
#include <iostream>

#include "fais/core/log.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/sim_fire/sim_fire_node.hpp"
#include "fais/sim_fire/standalone.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"firesim: the ResQ Freiburg fire model as a simulator of the run, or alone (--standalone)", "firesim"};
  fais::sim_fire::SimFireNodeOptions options;
  fais::sim_fire::StandaloneOptions standalone;
  bool alone = false;
  fais::transport::NodeFlags flags;
  app.add_option("--map", options.map_dir, "map folder (its config, and for --standalone the map)")->required();
  app.add_option("--seed", options.seed, "random seed (default: the map's random.seed)");
  app.add_option("--cache", options.cache_dir, "view-factor cache folder (default: none)");
  app.add_option("--checkpoint", options.checkpoint_file, "write the whole state here after every cycle");
  app.add_flag("--resume", options.resume, "start from --checkpoint (a restart after a kill)");
  app.add_option("--crash-after-update", options.crash_after_update,
                 "fault injection: exit (code 70) right after this cycle's update is acknowledged, before its checkpoint");
  app.add_flag("--standalone", alone, "run the model alone from the scenario's fires, no DDS");
  app.add_option("--cycles", standalone.cycles, "--standalone: cycles to run (default: the map's kernel.timesteps)")->check(CLI::PositiveNumber);
  app.add_option("--csv", standalone.csv, "--standalone: write the per-cycle rows here");
  std::string seeds;
  app.add_option("--seeds", seeds, "--standalone: seeds A-B, one city and one run each; mean and sd per cycle")
      ->excludes("--seed");
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    if (alone) {
      standalone.map_dir = options.map_dir;
      standalone.seed = options.seed;
      standalone.cache_dir = options.cache_dir;
      if (!seeds.empty()) standalone.seeds = fais::sim_fire::parse_seed_range(seeds);
      return fais::sim_fire::run_standalone_command(standalone, stop, std::cout);
    }
    if (options.resume && options.checkpoint_file.empty()) throw fais::InputError("--resume needs --checkpoint FILE");
    auto log = fais::make_process_logger("firesim", flags.log_level);
    if (flags.start_by_ms > 0) options.start_by = flags.start_deadline({});
    fais::transport::Participant participant(flags.participant("firesim"));
    fais::sim_fire::SimFireNode node(participant, std::move(options), stop, log);
    const int code = node.run();
    if (const std::string drops = flags.report_drops(participant); !drops.empty()) std::cout << drops << std::endl;
    return code;
  });
}
