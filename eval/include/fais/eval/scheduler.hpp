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
#include <optional>
#include <string>
#include <vector>

#include "fais/gis/scenario_maker.hpp"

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
/// A made case of a suite: a shipped map with a scenario made per seed (`fais scenario`) and
/// settings laid over the map's own (issue 27: the competition's ranges on the shipped maps).
struct SuiteCase {
  std::string name;                 ///< its results' name
  std::string map;                  ///< the map folder it starts from, relative to the source tree
  gis::ScenarioSpec scenario;       ///< the seed is each run's
  /// Laid over the map's config, in order: a file (relative to the map's config folder, e.g.
  /// comms/comms-06-noneChannel.cfg) is included, KEY=VALUE sets a key.
  std::vector<std::string> config;
};

struct Suite {
  std::filesystem::path file;
  std::string description;
  std::vector<std::string> maps;      ///< map folders, relative to the source tree
  std::vector<SuiteCase> cases;       ///< made cases (suite.cases)
  std::string tuning_seeds, report_seeds;
};

/// Reads a suite: NAME (eval/suites/NAME.cfg under `root`) or a file. Keys suite.description,
/// suite.maps (space-separated), suite.tuning-seeds and suite.report-seeds (fais eval's seed syntax),
/// which must not share a seed, and suite.cases (names) with for each NAME suite.case.NAME.map,
/// suite.case.NAME.scenario (fires=N brigades=N refuges=N hydrants=N gas-stations=N cluster=M
/// station=yes|no, each optional: the map's own counts) and suite.case.NAME.config (files and
/// KEY=VALUE). Throws fais::InputError naming the file and line, or a map folder
/// that is missing (with the command that unpacks it).
Suite read_suite(const std::string& name_or_file, const std::filesystem::path& root);

/// Writes case `c`'s map folder into `folder`: map/ links to the source map's, config/ is a copy of
/// its config with the case's settings included last. Throws fais::InputError for a settings file
/// the map does not have.
void write_case_folder(const SuiteCase& c, const std::filesystem::path& root, const std::filesystem::path& folder);

/// `fais eval`'s options, into `settings`.
void add_tournament_options(CLI::App& app, TournamentSettings& settings);
/// The record `fais run --runs FOLDER` made in `folder` if that run went to its end (its
/// summary.json says complete), the latest if several: what a tournament reads, not runs again.
std::optional<std::filesystem::path> complete_record(const std::filesystem::path& folder);

/// Runs the tournament, progress on stderr, the results page on stdout. 0: every run finished;
/// 1: some failed (listed on the page). Throws fais::InputError for bad settings and fais::Error
/// when `stopped` (the complete runs are kept).
int run_tournament(const TournamentSettings& settings, const std::function<bool()>& stopped);

}  // namespace fais::eval
