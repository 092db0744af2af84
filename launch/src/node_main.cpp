// fais_node: `./fais node`. Everything but flag parsing is in fais::launch::run_node.
#include <iostream>

#include "fais/core/stop_signal.hpp"
#include "fais/launch/node.hpp"
#include "fais/launch/run_flags.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"fais node: start firesim and/or scripted agents here for a run started elsewhere (fais run --remote)", "fais node"};
  fais::launch::NodeOptions options;
  std::filesystem::path root = ".";
  fais::launch::add_run_settings_flags(app, options, root, true);
  app.add_option("processes", options.processes, "what to start here: firesim, agents (all the run's scripted brigades), agent_<id>")
      ->required();
  return fais::transport::guarded_main(app, argc, argv, [&] {
    fais::launch::finish_run_settings(app, options, root);
    return fais::launch::run_node(options, stop, std::cout);
  });
}
