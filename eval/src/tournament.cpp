#include "fais/eval/tournament.hpp"

#include "fais/core/config.hpp"

#include <filesystem>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/kernel/run_record.hpp"
#include "fais/teams/teams.hpp"

namespace fais::eval {

namespace {

constexpr std::string_view kNoiseSuffix = "-noise";
constexpr std::string_view kWithoutPrefix = "fais-without-";
const std::span<const std::string_view> kModules = teams::modules();

std::string trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t");
  return std::string(s.substr(begin, end - begin + 1));
}

std::vector<std::string> split(std::string_view list, char by) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto end = list.find(by, start);
    parts.push_back(trim(list.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return parts;
}

std::uint64_t parse_seed(const std::string& text, const std::string& part) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }) || text.size() > 18) {
    throw InputError("--seeds: '" + part + "' is not a seed or a range A-B of seeds");
  }
  return std::stoull(text);
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

}  // namespace

Team parse_team(std::string_view name_view) {
  const std::string name = trim(name_view);
  std::string base = name;
  bool noise = false;
  if (base.size() > kNoiseSuffix.size() && base.ends_with(kNoiseSuffix)) {
    noise = true;
    base.resize(base.size() - kNoiseSuffix.size());
  }
  // TEAM@FILE: the team with FILE as its brigades' settings (`fais run --brigade-config`): a
  // strategy variant is a config file, compared beside the team it changes.
  std::string variant;
  if (const auto at = base.find('@'); at != std::string::npos) {
    variant = base.substr(at + 1);
    base.resize(at);
    if (variant.empty()) throw InputError("team '" + name + "': no settings file after '@'");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(variant, ec)) throw InputError("team '" + name + "': no settings file '" + variant + "'");
    variant = std::filesystem::absolute(variant).lexically_normal().string();
  }
  // A variant is named by its file's stem (its runs' folder too): fais@eval/variants/search.cfg
  // is fais@search.
  Team team{variant.empty() ? name : base + "@" + std::filesystem::path(variant).stem().string() + (noise ? std::string(kNoiseSuffix) : ""), {}, {}};
  // The brigade process's teams of the one table (fais/teams); the scripted test team plays none.
  const teams::Team* row = teams::find(base);
  if (row != nullptr && row->brigade) {
    team.run_args = {"--team", std::string(row->name)};
    team.description = std::string(row->description);
  } else if (base.starts_with(kWithoutPrefix) && std::find(kModules.begin(), kModules.end(), base.substr(kWithoutPrefix.size())) != kModules.end()) {
    const std::string module = base.substr(kWithoutPrefix.size());
    team.run_args = {"--team", "fais", "--without", module};
    team.description = "FAIS with its " + module + " module switched off";
  } else {
    throw InputError("no team '" + name + "': teams are " + teams::names_text(teams::names(true)) +
                     ", fais-without-MODULE (MODULE " + teams::modules_text() + "), each also with -noise");
  }
  if (!variant.empty()) {
    team.run_args.insert(team.run_args.end(), {"--brigade-config", variant});
    team.description += ", brigades' settings from " + variant;
    // A variant with station.* keys speaks to the station too (one file per strategy variant).
    if (Config::load(variant).has_prefix("station.")) {
      team.run_args.insert(team.run_args.end(), {"--station-config", variant});
      team.description += " (and the station's)";
    }
  }
  if (noise) {
    team.run_args.insert(team.run_args.end(), {"--noise", "0.2/0.2"});
    team.description += ", under channel noise 0.2/0.2 (failure/dropout on every channel)";
  }
  return team;
}

std::vector<Team> parse_teams(std::string_view list) {
  std::vector<Team> teams;
  std::set<std::string> seen;
  for (const std::string& name : split(list, ',')) {
    if (name.empty()) throw InputError("--teams: an empty name in '" + std::string(list) + "'");
    Team team = parse_team(name);
    if (!seen.insert(team.name).second) throw InputError("--teams: '" + team.name + "' is named twice");
    teams.push_back(std::move(team));
  }
  return teams;
}

std::vector<std::uint64_t> parse_seeds(std::string_view list) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const std::string& part : split(list, ',')) {
    const auto dash = part.find('-');
    std::uint64_t first = 0;
    std::uint64_t last = 0;
    if (dash == std::string::npos) {
      first = last = parse_seed(part, part);
    } else {
      first = parse_seed(trim(part.substr(0, dash)), part);
      last = parse_seed(trim(part.substr(dash + 1)), part);
      if (last < first) throw InputError("--seeds: '" + part + "' runs backwards");
      if (last - first >= 10000) throw InputError("--seeds: '" + part + "' is more than 10 000 seeds");
    }
    for (std::uint64_t s = first; s <= last; ++s) {
      if (!seen.insert(s).second) throw InputError("--seeds: seed " + std::to_string(s) + " is named twice");
      seeds.push_back(s);
    }
  }
  return seeds;
}

RunOutcome read_outcome(const std::filesystem::path& record, std::string team, std::string map, std::uint64_t seed) {
  RunOutcome outcome;
  outcome.team = std::move(team);
  outcome.map = std::move(map);
  outcome.seed = seed;
  outcome.record = record;
  const auto summary_file = record / "summary.json";
  std::ifstream in(summary_file);
  if (!in) throw InputError(summary_file.string() + ": cannot be read (the run did not finish?)");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(in);
    outcome.status = summary.at("status").get<std::string>();
    outcome.score = summary.at("building_damage_score").get<double>();
    outcome.burnt_ratio = summary.at("burnt_ratio").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_file.string() + ": " + e.what());
  }
  const auto sqlite = record / "run.sqlite";
  if (!std::filesystem::exists(sqlite)) throw InputError(sqlite.string() + ": missing");
  for (const kernel::CycleRow& row : kernel::RunRecord::read_cycles(sqlite)) {
    if (row.cycle < 1) continue;
    if (static_cast<std::size_t>(row.cycle) > outcome.score_by_cycle.size()) outcome.score_by_cycle.resize(row.cycle, 1.0);
    outcome.score_by_cycle[row.cycle - 1] = row.building_damage_score;
  }
  outcome.anatomy = anatomy_of(sqlite);
  add_station_knowledge(*outcome.anatomy, record);
  return outcome;
}

Spread spread_of(const std::vector<double>& values) {
  Spread s;
  s.n = values.size();
  if (values.empty()) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return s;
}

std::vector<Standing> standings(const std::vector<RunOutcome>& outcomes, const std::string& map, const std::vector<Team>& teams) {
  std::vector<Standing> table;
  for (const Team& team : teams) {
    std::vector<double> scores;
    std::vector<double> burnt;
    Standing standing;
    standing.team = team.name;
    for (const RunOutcome& o : outcomes) {
      if (o.map != map || o.team != team.name) continue;
      scores.push_back(o.score);
      burnt.push_back(o.burnt_ratio);
      if (o.status != "complete") ++standing.incomplete;
    }
    if (scores.empty()) continue;
    if (team.name != "b0") {
      int wins = 0, both = 0;
      for (const RunOutcome& o : outcomes) {
        if (o.map != map || o.team != team.name) continue;
        for (const RunOutcome& b : outcomes) {
          if (b.map == map && b.team == "b0" && b.seed == o.seed) {
            ++both;
            wins += o.score > b.score ? 1 : 0;
          }
        }
      }
      if (both > 0) standing.beats_b0 = std::pair(wins, both);
    }
    standing.score = spread_of(scores);
    standing.burnt_ratio = spread_of(burnt);
    table.push_back(standing);
  }
  std::stable_sort(table.begin(), table.end(), [](const Standing& a, const Standing& b) { return a.score.mean > b.score.mean; });
  const auto null_team = std::find_if(table.begin(), table.end(), [](const Standing& s) { return s.team == "null"; });
  if (null_team != table.end() && !table.empty() && table.front().score.mean > null_team->score.mean) {
    const double null_mean = null_team->score.mean;
    const double best = table.front().score.mean;
    for (Standing& s : table) s.gap_closed = (s.score.mean - null_mean) / (best - null_mean);
  }
  return table;
}

namespace {
// A real team plays by the rules and does something: not the null team, not an oracle.
bool is_real_team(const std::string& team) { return team != "null" && team.find("oracle") == std::string::npos; }
}  // namespace

std::vector<SuiteSummary> suite_summary(const std::vector<RunOutcome>& outcomes, const std::vector<std::string>& maps, const std::vector<Team>& teams) {
  const auto baseline = [](const std::string& team) { return team == "b0" || team == "b2" || team == "b3"; };
  std::vector<SuiteSummary> out;
  for (const Team& team : teams) {
    SuiteSummary summary;
    summary.team = team.name;
    out.push_back(summary);
  }
  std::vector<std::vector<double>> ratios(teams.size());
  for (const std::string& map : maps) {
    const auto table = standings(outcomes, map, teams);
    std::optional<double> best_baseline, best_real;
    for (const Standing& s : table) {
      if (baseline(s.team)) best_baseline = std::min(best_baseline.value_or(1.0), 1.0 - s.score.mean);
      if (is_real_team(s.team)) best_real = std::max(best_real.value_or(0.0), s.score.mean);
    }
    for (std::size_t t = 0; t < teams.size(); ++t) {
      const auto it = std::find_if(table.begin(), table.end(), [&](const Standing& s) { return s.team == teams[t].name; });
      if (it == table.end()) continue;
      SuiteSummary& sum = out[t];
      const double damage = 1.0 - it->score.mean;
      sum.mean_damage += damage;
      ++sum.maps;
      if (is_real_team(it->team) && best_real && it->score.mean >= *best_real) ++sum.first;
      if (best_baseline && *best_baseline > 0) ratios[t].push_back(damage / *best_baseline);
    }
  }
  for (std::size_t t = 0; t < out.size(); ++t) {
    if (out[t].maps > 0) out[t].mean_damage /= out[t].maps;
    if (!ratios[t].empty()) {
      double sum = 0;
      for (const double r : ratios[t]) sum += r;
      out[t].damage_over_best_baseline = sum / static_cast<double>(ratios[t].size());
    }
  }
  std::erase_if(out, [](const SuiteSummary& s) { return s.maps == 0; });
  return out;
}

namespace {

/// Why each team scored so on a map: the anatomy of its runs (anatomy.hpp), mean over seeds.
std::string anatomy_table(const std::vector<RunOutcome>& outcomes, const std::string& map, const std::vector<Team>& teams) {
  std::ostringstream md;
  bool any = false;
  for (const Team& team : teams) {
    std::vector<const RunAnatomy*> runs;
    for (const RunOutcome& o : outcomes)
      if (o.map == map && o.team == team.name && o.anatomy) runs.push_back(&*o.anatomy);
    if (runs.empty()) continue;
    if (!any) {
      md << "\nWhy (mean over seeds, from the records; `fais report RUN` gives one run): buildings that caught fire, "
            "the median cycles from catching fire to the first water, those never sprayed; the share of water by the "
            "target's fieryness the cycle before (1 heating, 2 burning, 3 inferno, 5-7 put out) and on buildings that "
            "burnt out anyway; the share of brigade-cycles moving, stopped in traffic, spraying, refilling and idle; "
            "the share of the buildings on fire its station knew of (mean over cycles; teams with a FAIS station).\n\n"
            "| team | caught fire | to first water | never sprayed | water 1 / 2 / 3 / 5-7 | on burnt out | "
            "moving / stopped / spraying / refilling / idle | station knew |\n|---|---|---|---|---|---|---|---|\n";
      any = true;
    }
    double fire = 0, wait = 0, never = 0, burnt = 0, knew = 0;
    int waited = 0, knowing = 0;
    std::array<double, 4> water{};
    std::array<double, 5> doing{};
    const std::array<const char*, 5> kDoing{"moving", "stopped", "extinguishing", "refilling", "idle"};
    for (const RunAnatomy* a : runs) {
      fire += a->buildings_ignited;
      never += a->never_sprayed;
      if (a->median_cycles_to_water) wait += *a->median_cycles_to_water, ++waited;
      if (a->station_knew_share) knew += *a->station_knew_share, ++knowing;
      const double total = std::max<double>(1.0, static_cast<double>(a->water_l));
      water[0] += a->water_by_fieryness[1] / total;
      water[1] += a->water_by_fieryness[2] / total;
      water[2] += a->water_by_fieryness[3] / total;
      water[3] += (a->water_by_fieryness[5] + a->water_by_fieryness[6] + a->water_by_fieryness[7]) / total;
      burnt += a->water_on_burnt_out_l / total;
      double cycles = 0;
      for (const auto& [status, n] : a->brigade_cycles) cycles += static_cast<double>(n);
      for (std::size_t k = 0; k < kDoing.size(); ++k) {
        const auto it = a->brigade_cycles.find(kDoing[k]);
        doing[k] += it == a->brigade_cycles.end() || cycles == 0 ? 0.0 : static_cast<double>(it->second) / cycles;
      }
    }
    const double n = static_cast<double>(runs.size());
    const auto share = [&](double v) { return fixed(100.0 * v / n, 0) + "%"; };
    md << "| " << team.name << " | " << fixed(fire / n, 1) << " | " << (waited ? fixed(wait / waited, 1) : std::string("-"))
       << " | " << fixed(never / n, 1) << " | " << share(water[0]) << " / " << share(water[1]) << " / " << share(water[2])
       << " / " << share(water[3]) << " | " << share(burnt) << " | " << share(doing[0]) << " / " << share(doing[1]) << " / "
       << share(doing[2]) << " / " << share(doing[3]) << " / " << share(doing[4]) << " | "
       << (knowing ? fixed(100.0 * knew / knowing, 0) + "%" : std::string("-")) << " |\n";
  }
  return md.str();
}

}  // namespace

std::string results_markdown(const std::vector<RunOutcome>& outcomes, const std::vector<std::string>& maps,
                             const std::vector<Team>& teams, const std::vector<std::uint64_t>& seeds,
                             const std::string& command) {
  std::ostringstream md;
  md << "# Tournament\n\n`" << command << "`\n\n";
  md << "Building damage score (1 = nothing damaged) and burnt ratio after the last cycle, mean +- sample "
        "standard deviation over seeds ";
  for (std::size_t i = 0; i < seeds.size(); ++i) md << (i ? ", " : "") << seeds[i];
  md << ", the same seeds for every team; every run the whole system in lockstep. *Gap closed*: (team - "
        "B-null) / (best - B-null), in mean score. Each run's record is listed in runs.csv.\n";
  for (const std::string& map : maps) {
    std::size_t cycles = 0;  // the runs' length: --cycles, or the map's kernel.timesteps
    for (const RunOutcome& o : outcomes)
      if (o.map == map) cycles = std::max(cycles, o.score_by_cycle.size());
    md << "\n## " << map << (cycles > 0 ? " (" + std::to_string(cycles) + " cycles)" : std::string()) << "\n\n";
    const auto table = standings(outcomes, map, teams);
    if (table.empty()) {
      md << "(no runs)\n";
      continue;
    }
    md << "| rank | team | score | burnt ratio | gap closed | beats B0 | runs |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < table.size(); ++i) {
      const Standing& s = table[i];
      md << "| " << i + 1 << " | " << s.team << " | " << fixed(s.score.mean, 4) << " +- " << fixed(s.score.sd, 4) << " | "
         << fixed(s.burnt_ratio.mean, 4) << " +- " << fixed(s.burnt_ratio.sd, 4) << " | "
         << (s.gap_closed ? fixed(100.0 * *s.gap_closed, 1) + "%" : std::string("-")) << " | "
         << (s.beats_b0 ? std::to_string(s.beats_b0->first) + "/" + std::to_string(s.beats_b0->second) : std::string("-")) << " | " << s.score.n;
      if (s.incomplete > 0) md << " (" << s.incomplete << " incomplete)";
      md << " |\n";
    }
    // Issue 27's rule for a benchmark: a scenario on which every real team scores within 0.005
    // cannot tell teams apart.
    std::optional<double> low, high;
    for (const Standing& s : table) {
      if (!is_real_team(s.team)) continue;
      low = std::min(low.value_or(s.score.mean), s.score.mean);
      high = std::max(high.value_or(s.score.mean), s.score.mean);
    }
    if (low && high && *high - *low <= 0.005 && table.size() > 2) {
      md << "\nEvery real team is within " << fixed(*high - *low, 4) << " of the others here: this scenario cannot tell teams apart.\n";
    }
    md << anatomy_table(outcomes, map, teams);
    md << "\n![score over cycles, " << map << "](plots/" << map << ".png)\n";
  }
  if (maps.size() > 1) {
    md << "\n## Over all maps\n\nMean damage (1 - score) over the maps; the mean over the maps of the team's damage divided "
          "by the least any of b0, b2 and b3 left on that map (below 1: better than the best baseline); the maps where it has "
          "the best mean score of the real teams (not null, not an oracle), ties included.\n\n"
          "| team | mean damage | damage / best baseline's | first on | maps |\n|---|---|---|---|---|\n";
    for (const SuiteSummary& s : suite_summary(outcomes, maps, teams)) {
      md << "| " << s.team << " | " << fixed(s.mean_damage, 4) << " | "
         << (s.damage_over_best_baseline ? fixed(*s.damage_over_best_baseline, 2) : std::string("-")) << " | " << s.first << " | " << s.maps << " |\n";
    }
  }
  md << "\n## Teams\n\n";
  for (const Team& team : teams) {
    md << "- **" << team.name << "**: " << team.description << " (`fais run";
    for (const std::string& a : team.run_args) md << ' ' << a;
    md << "`)\n";
  }
  return md.str();
}

std::string runs_csv(const std::vector<RunOutcome>& outcomes, const std::filesystem::path& base) {
  std::ostringstream csv;
  csv << "team,map,seed,building_damage_score,burnt_ratio,status,record\n";
  for (const RunOutcome& o : outcomes) {
    csv << o.team << ',' << o.map << ',' << o.seed << ',' << fixed(o.score, 6) << ',' << fixed(o.burnt_ratio, 6) << ',' << o.status
        << ',' << std::filesystem::relative(o.record, base).generic_string() << '\n';
  }
  return csv.str();
}

std::string score_curves(const std::vector<RunOutcome>& outcomes, const std::string& map, const std::vector<Team>& teams) {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> means;
  std::size_t cycles = 0;
  for (const Team& team : teams) {
    std::vector<const RunOutcome*> runs;
    for (const RunOutcome& o : outcomes) {
      if (o.map == map && o.team == team.name && !o.score_by_cycle.empty()) runs.push_back(&o);
    }
    if (runs.empty()) continue;
    std::size_t longest = 0;
    for (const RunOutcome* r : runs) longest = std::max(longest, r->score_by_cycle.size());
    std::vector<double> mean(longest, 0.0);
    for (std::size_t c = 0; c < longest; ++c) {
      double sum = 0;
      for (const RunOutcome* r : runs) sum += c < r->score_by_cycle.size() ? r->score_by_cycle[c] : r->score_by_cycle.back();
      mean[c] = sum / static_cast<double>(runs.size());
    }
    columns.push_back(team.name);
    means.push_back(std::move(mean));
    cycles = std::max(cycles, longest);
  }
  std::ostringstream data;
  data << "cycle";
  for (const std::string& c : columns) data << ' ' << c;
  data << '\n';
  for (std::size_t c = 0; c < cycles; ++c) {
    data << c + 1;
    for (const auto& mean : means) data << ' ' << fixed(c < mean.size() ? mean[c] : mean.back(), 6);
    data << '\n';
  }
  return data.str();
}

std::string plot_script(const std::string& map, const std::filesystem::path& data, const std::filesystem::path& png,
                        const std::vector<std::string>& columns) {
  std::ostringstream gp;
  // pngcairo draws antialiased lines; gnuplot-nox (Debian) has it without an X server.
  gp << "set terminal pngcairo size 900,540 font 'sans,11'\n"
     << "set output '" << png.generic_string() << "'\n"
     << "set title 'Building damage score over cycles, " << map << " (mean over seeds)'\n"
     << "set xlabel 'cycle'\nset ylabel 'building damage score'\nset yrange [0:1.02]\nset key bottom left\nset grid\n";
  // gnuplot's default colours repeat after eight; a tournament with ablations has more teams. Ten
  // distinct colours, then the same again dashed.
  static const char* const kColours[] = {"#000000", "#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                         "#ff7f00", "#a65628", "#f781bf", "#999999", "#17becf"};
  gp << "plot ";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    gp << (i ? ", \\\n     " : "") << "'" << data.generic_string() << "' using 1:" << i + 2 << " with lines linewidth 2 linecolor rgb '"
       << kColours[i % 10] << "' dashtype " << 1 + i / 10 << " title '" << columns[i] << "'";
  }
  gp << '\n';
  return gp.str();
}

std::filesystem::path run_folder(const std::filesystem::path& out, const std::string& team, const std::string& map, std::uint64_t seed) {
  return out / "runs" / team / (map + "-seed" + std::to_string(seed));
}

}  // namespace fais::eval
