#pragma once
// The tournament's scheduler (issue 15): every team on every map and seed, each run the whole
// system (`fais run`, lockstep, a child process) in a folder of its own under OUT/runs, then the
// results page (OUT/results.md), every run's figures (OUT/runs.csv) and a plot of the score over
// cycles per map (OUT/plots/MAP.png, gnuplot). A run whose record is already complete in OUT is
// read, not run again (fresh runs it anew), so an interrupted tournament goes on where it stopped.
// Map, then seed, then team: a tournament cut short still has every team on the seeds it reached.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fais::eval {

/// What `fais eval` is asked, as its command line gives it.
struct TournamentSettings {
  std::string root = ".";              ///< the FAIS source tree
  std::string teams = "null,b0,b2,fais";
  std::vector<std::string> maps;       ///< map folders
  std::string seeds = "1-5";
  std::string out;                     ///< results folder; empty: ROOT/runs/eval
  int cycles = 0;                      ///< cycles per run; 0: each map's kernel.timesteps, as `fais run` plays it
  int agents = -1;                     ///< brigades per run; -1: every fire brigade of the scenario
  bool fresh = false;
  int run_timeout_s = 900;
  std::string scenarios = "shipped";   ///< shipped, generated or both
};

/// `fais eval`'s options, into `settings`.
void add_tournament_options(CLI::App& app, TournamentSettings& settings);

/// Runs the tournament, progress on stderr, the results page on stdout. 0: every run finished;
/// 1: some failed (listed on the page). Throws fais::InputError for bad settings and fais::Error
/// when `stopped` (the complete runs are kept).
int run_tournament(const TournamentSettings& settings, const std::function<bool()>& stopped);

}  // namespace fais::eval
