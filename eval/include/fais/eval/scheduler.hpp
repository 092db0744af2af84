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
#include <filesystem>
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
  /// --suite: a benchmark file (eval/suites/NAME.cfg, or a path) naming its maps and its two seed
  /// ranges; then --seeds may be "tuning" (the default) or "report".
  std::string suite;
};

/// A benchmark (issue 27): maps, and two seed ranges kept apart, tuning seeds for every design
/// choice, report seeds for the published table only.
struct Suite {
  std::filesystem::path file;
  std::string description;
  std::vector<std::string> maps;      ///< map folders, relative to the source tree
  std::string tuning_seeds, report_seeds;
};

/// Reads a suite: NAME (eval/suites/NAME.cfg under `root`) or a file. Keys suite.description,
/// suite.maps (space-separated), suite.tuning-seeds and suite.report-seeds (fais eval's seed syntax),
/// which must not share a seed. Throws fais::InputError naming the file and line, or a map folder
/// that is missing (with the command that unpacks it).
Suite read_suite(const std::string& name_or_file, const std::filesystem::path& root);

/// `fais eval`'s options, into `settings`.
void add_tournament_options(CLI::App& app, TournamentSettings& settings);

/// Runs the tournament, progress on stderr, the results page on stdout. 0: every run finished;
/// 1: some failed (listed on the page). Throws fais::InputError for bad settings and fais::Error
/// when `stopped` (the complete runs are kept).
int run_tournament(const TournamentSettings& settings, const std::function<bool()>& stopped);

}  // namespace fais::eval
