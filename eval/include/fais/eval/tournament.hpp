#pragma once
// A tournament of teams on maps and seeds (issue 15): what each run is (the `fais run` command
// line of a team), what came out of it (its record), and the results table the paper's Table 1
// would have been had it measured: building damage score and burnt ratio, mean and standard
// deviation over the same seeds for every team, ranked, with the share of the gap from B-null to
// the best team that each team closes. No DDS, no processes: fais_eval runs them.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fais/eval/anatomy.hpp"

namespace fais::eval {

/// A team as `fais eval --teams` names it, and the `fais run` options that make it.
struct Team {
  std::string name;                  ///< as given: "fais", "fais-without-station", "b0-noise", ...; "fais@STEM" for TEAM@FILE
  std::vector<std::string> run_args; ///< e.g. {"--team", "fais", "--without", "station"}
  std::string description;           ///< one line for the table's legend
};

/// Parses one team name: null, b0, b2 (strategies.md 1.1), b3 (1.2), fais, fais-without-MODULE (MODULE
/// station, prediction, traffic or critical: that module of team fais switched off), and any of
/// these with "-noise" (channel noise 0.2/0.2 on every channel, issue 15's noise case), and TEAM@FILE:
/// the team with FILE as its brigades' settings (`fais run --brigade-config FILE`), named TEAM@STEM. Throws
/// fais::InputError naming the name and the ones that exist.
Team parse_team(std::string_view name);
/// A comma-separated list of teams, in the order given; a team named twice is an error.
std::vector<Team> parse_teams(std::string_view list);
/// Seeds "A-B" (inclusive), "A,B,C" or a mix ("1-3,7"); each once, in the order given. Throws
/// fais::InputError naming the bad part.
std::vector<std::uint64_t> parse_seeds(std::string_view list);

/// One run's result, read from its record folder.
struct RunOutcome {
  std::string team;
  std::string map;  ///< the map folder's name (sakae, kobe)
  std::uint64_t seed = 0;
  std::filesystem::path record;  ///< the run folder (summary.json, run.sqlite)
  std::string status;            ///< summary.json's status ("complete" when it ran to the end)
  double score = 0;              ///< building damage score after the last cycle
  double burnt_ratio = 0;
  std::vector<double> score_by_cycle;  ///< index c-1: after cycle c
  std::optional<RunAnatomy> anatomy;   ///< why: from the record (read_outcome fills it)
};

/// Reads a finished run's folder: summary.json for the final figures, run.sqlite's cycle table
/// for the curve. Throws fais::InputError naming the file and the fault.
RunOutcome read_outcome(const std::filesystem::path& record, std::string team, std::string map, std::uint64_t seed);

/// Mean and sample standard deviation (n - 1; 0 for one value).
struct Spread {
  double mean = 0;
  double sd = 0;
  std::size_t n = 0;
};
Spread spread_of(const std::vector<double>& values);

/// One team on one map over its seeds.
struct Standing {
  std::string team;
  Spread score;
  Spread burnt_ratio;
  /// (mean score - B-null's) / (best team's - B-null's); none without a null team among the teams
  /// or when no team beats null.
  std::optional<double> gap_closed;
  std::size_t incomplete = 0;  ///< runs whose status was not "complete"
  /// Seeds on which it scored above team b0, of the seeds both played; none for b0 itself or
  /// without b0 among the teams.
  std::optional<std::pair<int, int>> beats_b0;
};
/// The teams on `map`, best mean score first (ties: the order given); the null team is the one
/// named "null".
std::vector<Standing> standings(const std::vector<RunOutcome>& outcomes, const std::string& map, const std::vector<Team>& teams);

/// One team over every map of a tournament (the suite's summary, issue 27): its mean damage
/// (1 - score) over the maps, and the mean over the maps of its damage divided by the least that
/// any of b0, b2 and b3 left there (none without one of them), and the maps where it is first
/// among the real teams (not null, not an oracle) by mean score, ties included.
struct SuiteSummary {
  std::string team;
  double mean_damage = 0;
  std::optional<double> damage_over_best_baseline;
  int maps = 0;
  int first = 0;
};
std::vector<SuiteSummary> suite_summary(const std::vector<RunOutcome>& outcomes, const std::vector<std::string>& maps, const std::vector<Team>& teams);

/// The results page: the command, one table per map (rank, team, score mean +- sd, burnt ratio,
/// gap closed), the legend, and each plot's file. Only figures from `outcomes`: the same runs
/// give the same text.
std::string results_markdown(const std::vector<RunOutcome>& outcomes, const std::vector<std::string>& maps,
                             const std::vector<Team>& teams, const std::vector<std::uint64_t>& seeds,
                             const std::string& command);
/// One line per run (team, map, seed, score, burnt ratio, status, record folder relative to
/// `base`), a header first.
std::string runs_csv(const std::vector<RunOutcome>& outcomes, const std::filesystem::path& base);

/// The mean score after each cycle over a team's seeds on `map`, one column per team (gnuplot's
/// data file: "cycle team1 team2 ..."; a team without runs is left out).
std::string score_curves(const std::vector<RunOutcome>& outcomes, const std::string& map, const std::vector<Team>& teams);
/// A gnuplot script that draws `data` (score_curves) into `png`.
std::string plot_script(const std::string& map, const std::filesystem::path& data, const std::filesystem::path& png,
                        const std::vector<std::string>& columns);

/// Where a run's folder goes under the results folder: runs/TEAM/MAP-seedS.
std::filesystem::path run_folder(const std::filesystem::path& out, const std::string& team, const std::string& map, std::uint64_t seed);

}  // namespace fais::eval
