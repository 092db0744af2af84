// fais_spy: look at a running FAIS system with DDS eyes. `list` shows who is on the domain and
// what they write and read; `echo TOPIC` prints a topic's samples as JSON lines.
#include <iostream>

#include "cli.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/transport/node_flags.hpp"

int main(int argc, char** argv) {
  // Before any DDS thread exists, so that only the signal thread receives SIGINT/SIGTERM.
  fais::spy::Wakeup wakeup;
  fais::StopSignal signals([&](int) { wakeup.stop(); });

  CLI::App app{"fais_spy: list the participants, topics and QoS of a running FAIS system, or print a topic's samples as JSON"};
  fais::spy::CommandLine line;
  fais::spy::add_command_line(app, line);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    fais::spy::complete_command_line(app, line);
    fais::spy::SpyParticipant spy(line.participant, wakeup);
    if (line.is_list()) return fais::spy::run_list(spy, wakeup, line.list, std::cout);
    return fais::spy::run_echo(spy, wakeup, line.echo, std::cout);
  });
}
