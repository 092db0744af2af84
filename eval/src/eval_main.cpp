// fais_eval: `./fais eval`, a tournament (fais/eval/scheduler.hpp): every team on every map and
// seed, each run the whole system in lockstep; a results table and plots.
#include <CLI/CLI.hpp>
#include <iostream>

#include "fais/core/error.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/eval/scheduler.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fais eval: every team on every map and seed, each the whole system in lockstep; a results table and plots",
               "fais eval"};
  fais::eval::TournamentSettings settings;
  fais::eval::add_tournament_options(app, settings);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  try {
    return fais::eval::run_tournament(settings, [&] { return stop.stopped(); });
  } catch (const std::exception& e) {
    std::cerr << "fais eval: " << e.what() << std::endl;
    return 2;
  }
}
