// fais_run: `./fais run`. Everything but flag parsing is in fais::launch::run_system.
#include <iostream>

#include "fais/core/stop_signal.hpp"
#include "fais/launch/run.hpp"
#include "fais/launch/run_flags.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"fais run: a whole FAIS simulation, each process on its own, over DDS on this machine", "fais run"};
  fais::launch::RunOptions options;
  std::filesystem::path root = ".";
  fais::launch::add_run_settings_flags(app, options, root, false);
  app.add_option("--remote", options.remote, "process groups started elsewhere with `fais node`: firesim, agents")
      ->delimiter(',');
  app.add_option("--noise", options.noise,
                 "channel noise: FAILURE/DROPOUT on every channel (e.g. 0.2/0.2) or CH=FAILURE/DROPOUT; repeatable");
  app.add_option("--kill", options.kills, "PROCESS@CYCLE[+DELAY]: SIGKILL firesim or agent_<id> as CYCLE begins, restart after DELAY (default 2s)");
  return fais::transport::guarded_main(app, argc, argv, [&] {
    fais::launch::finish_run_settings(app, options, root);
    return fais::launch::run_system(options, stop, std::cout);
  });
}
