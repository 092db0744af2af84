#include "fais/eval/scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/core/world.hpp"
#include "fais/eval/tournament.hpp"
#include "fais/kernel/kernel_config.hpp"
#include "fais/teams/teams.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/scenario_maker.hpp"
#include "fais/process/process.hpp"

namespace fais::eval {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw fais::Error(file.string() + ": cannot be written");
}

std::string minutes(double seconds) {
  std::ostringstream out;
  if (seconds < 90) {
    out << static_cast<int>(seconds + 0.5) << " s";
  } else {
    out << static_cast<int>(seconds / 60 + 0.5) << " min";
  }
  return out.str();
}

}  // namespace

std::optional<fs::path> complete_record(const fs::path& folder) {
  if (!fs::is_directory(folder)) return std::nullopt;
  std::optional<fs::path> found;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_directory() || !fs::exists(entry.path() / "summary.json") || !fs::exists(entry.path() / "run.sqlite")) continue;
    // A run stopped midway (its tournament interrupted) has a summary too, but is no result.
    const auto summary = nlohmann::json::parse(std::ifstream(entry.path() / "summary.json"), nullptr, false);
    if (summary.is_discarded() || summary.value("status", std::string()) != "complete") continue;
    if (!found || entry.path().filename() > found->filename()) found = entry.path();
  }
  return found;
}

void add_tournament_options(CLI::App& app, TournamentSettings& settings) {
  app.add_option("--root", settings.root, "the FAIS source tree (set by ./fais)");
  app.add_option("--teams", settings.teams, "comma-separated teams: " + teams::names_text(teams::names(true)) + ", fais-without-MODULE (MODULE " + teams::modules_text() + "), TEAM@FILE (FILE: its brigades' settings" +
                     "), each also with -noise (0.2/0.2)")
      ->capture_default_str();
  auto* maps = app.add_option("--maps", settings.maps, "map folders (e.g. maps/sakae maps/kobe)")->check(CLI::ExistingDirectory);
  auto* suite = app.add_option("--suite", settings.suite,
                               "a benchmark: eval/suites/NAME.cfg (rcr2019, ...) or a file; its maps, and its tuning seeds "
                               "unless --seeds report");
  maps->excludes(suite);
  app.add_option("--seeds", settings.seeds, "seeds: A-B, A,B,C or a mix; with --suite: tuning (default) or report")
      ->capture_default_str();
  app.add_option("--out", settings.out, "results folder (default: runs/eval-TEAMS in the source tree)");
  app.add_option("--cycles", settings.cycles, "cycles per run (default: each map's kernel.timesteps)")->check(CLI::PositiveNumber);
  app.add_option("--agents", settings.agents, "brigades per run (default: every fire brigade of each map's scenario)")->check(CLI::NonNegativeNumber);
  app.add_option("--scenarios", settings.scenarios,
                 "shipped (each map's own scenario), generated (per seed S a scenario made as `fais scenario --map DIR --seed S` "
                 "makes it; the map is named MAP-gen) or both")
      ->check(CLI::IsMember({"shipped", "generated", "both"}))
      ->capture_default_str();
  app.add_flag("--fresh", settings.fresh, "run again runs whose complete record is already in the results folder");
  app.add_option("--run-timeout", settings.run_timeout_s, "seconds one run may take before it is stopped and counted as failed")
      ->check(CLI::PositiveNumber)->capture_default_str();
}

Suite read_suite(const std::string& name_or_file, const fs::path& root) {
  const fs::path file = name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".cfg")
                            ? fs::path(name_or_file)
                            : root / "eval" / "suites" / (name_or_file + ".cfg");
  if (!fs::is_regular_file(file)) {
    std::string known;
    if (fs::is_directory(root / "eval" / "suites"))
      for (const auto& e : fs::directory_iterator(root / "eval" / "suites"))
        if (e.path().extension() == ".cfg") known += (known.empty() ? "" : ", ") + e.path().stem().string();
    throw fais::InputError("--suite " + name_or_file + ": no such suite (" + file.string() + "); suites: " + known);
  }
  const fais::Config config = fais::Config::load(file);
  const auto where = [&](const std::string& key) {
    const auto at = config.origin(key);
    return at ? at->file + ":" + std::to_string(at->line) + ": " : file.string() + ": ";
  };
  Suite s;
  s.file = file;
  s.description = config.get_string("suite.description", "");
  std::istringstream maps(config.get_string("suite.maps", ""));
  for (std::string m; maps >> m;) s.maps.push_back(m);
  if (s.maps.empty()) throw fais::InputError(where("suite.maps") + "suite.maps: no map folders");
  for (const std::string& m : s.maps) {
    const fs::path dir = fs::path(m).is_absolute() ? fs::path(m) : root / m;
    if (!fs::is_directory(dir)) {
      throw fais::InputError(where("suite.maps") + "suite.maps: " + m + " is not a map folder" +
                             (m.find("rcr2019") != std::string::npos ? " (unpack the packages: ./fais unpack ../shared/maps/rcr2019/*.tar.gz)" : ""));
    }
  }
  s.tuning_seeds = config.get_string("suite.tuning-seeds", "");
  s.report_seeds = config.get_string("suite.report-seeds", "");
  for (const char* key : {"suite.tuning-seeds", "suite.report-seeds"}) {
    const std::string v = config.get_string(key, "");
    if (v.empty()) throw fais::InputError(where(key) + key + ": missing");
    try {
      (void)parse_seeds(v);
    } catch (const fais::InputError& e) {
      throw fais::InputError(where(key) + key + ": " + e.what());
    }
  }
  std::istringstream cases(config.get_string("suite.cases", ""));
  for (std::string name; cases >> name;) {
    const std::string prefix = "suite.case." + name + ".";
    SuiteCase c;
    c.name = name;
    c.map = config.get_string(prefix + "map", "");
    if (c.map.empty()) throw fais::InputError(where("suite.cases") + "suite.cases: case '" + name + "' has no " + prefix + "map");
    const fs::path dir = fs::path(c.map).is_absolute() ? fs::path(c.map) : root / c.map;
    if (!fs::is_directory(dir)) throw fais::InputError(where(prefix + "map") + prefix + "map: " + c.map + " is not a map folder");
    std::istringstream scenario(config.get_string(prefix + "scenario", ""));
    for (std::string token; scenario >> token;) {
      const auto eq = token.find('=');
      const std::string key = token.substr(0, eq), value = eq == std::string::npos ? "" : token.substr(eq + 1);
      const auto bad = [&](const std::string& why) {
        return fais::InputError(where(prefix + "scenario") + prefix + "scenario: '" + token + "': " + why);
      };
      if (key == "station") {
        if (value != "yes" && value != "no") throw bad("station=yes or station=no");
        c.scenario.fire_station = value == "yes";
        continue;
      }
      double number = 0;
      try {
        std::size_t used = 0;
        number = std::stod(value, &used);
        if (used != value.size() || number < 0) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw bad("expected KEY=NUMBER (a number >= 0)");
      }
      const int count = static_cast<int>(number);
      if (key == "fires") c.scenario.fires = count;
      else if (key == "brigades") c.scenario.brigades = count;
      else if (key == "refuges") c.scenario.refuges = count;
      else if (key == "hydrants") c.scenario.hydrants = count;
      else if (key == "gas-stations") c.scenario.gas_stations = count;
      else if (key == "cluster") c.scenario.fire_cluster_m = number;
      else throw bad("no such key (fires, brigades, refuges, hydrants, gas-stations, cluster, station)");
    }
    std::istringstream settings(config.get_string(prefix + "config", ""));
    for (std::string token; settings >> token;) {
      if (token.find('=') == std::string::npos && !fs::is_regular_file(dir / "config" / token)) {
        throw fais::InputError(where(prefix + "config") + prefix + "config: " + (dir / "config" / token).string() + " does not exist");
      }
      c.config.push_back(token);
    }
    s.cases.push_back(std::move(c));
  }
  const auto tuning = parse_seeds(s.tuning_seeds), report = parse_seeds(s.report_seeds);
  for (const std::uint64_t seed : tuning)
    if (std::find(report.begin(), report.end(), seed) != report.end())
      throw fais::InputError(where("suite.report-seeds") + "seed " + std::to_string(seed) +
                             " is both a tuning and a report seed: weights chosen on it would be reported on it");
  return s;
}

void write_case_folder(const SuiteCase& c, const fs::path& root, const fs::path& folder) {
  const fs::path source = fs::absolute(fs::path(c.map).is_absolute() ? fs::path(c.map) : root / c.map).lexically_normal();
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::create_directory_symlink(source / "map", folder / "map");
  fs::copy(source / "config", folder / "config", fs::copy_options::recursive);
  std::ostringstream settings;
  settings << "# suite case " << c.name << ": " << source.string() << "'s config, then these (fais eval wrote this file)\n";
  for (const std::string& token : c.config) {
    const auto eq = token.find('=');
    if (eq == std::string::npos) {
      if (!fs::is_regular_file(folder / "config" / token)) throw fais::InputError("suite case " + c.name + ": no config file " + (source / "config" / token).string());
      settings << "!include " << token << "\n";
    } else {
      settings << token.substr(0, eq) << ": " << token.substr(eq + 1) << "\n";
    }
  }
  write_file(folder / "config" / "zz-suite-case.cfg", settings.str());
  // load_map_config reads kernel.cfg (which includes the rest) when there is one, else every
  // .cfg in name order: the case's settings come last either way.
  if (fs::exists(folder / "config" / "kernel.cfg")) {
    std::ofstream(folder / "config" / "kernel.cfg", std::ios::app) << "\n!include zz-suite-case.cfg\n";
  }
}

int run_tournament(const TournamentSettings& given, const std::function<bool()>& stopped) {
  TournamentSettings settings = given;
  std::vector<SuiteCase> cases;
  if (!settings.suite.empty()) {
    const Suite suite = read_suite(settings.suite, settings.root);
    cases = suite.cases;
    settings.maps.clear();
    for (const std::string& m : suite.maps) settings.maps.push_back((fs::path(m).is_absolute() ? fs::path(m) : fs::path(settings.root) / m).string());
    if (settings.seeds == "tuning" || settings.seeds == TournamentSettings{}.seeds) settings.seeds = suite.tuning_seeds;
    else if (settings.seeds == "report") settings.seeds = suite.report_seeds;
    else throw fais::InputError("--seeds " + settings.seeds + " with --suite: say tuning or report (" + suite.file.string() + ")");
    std::cerr << "[eval] suite " << suite.file.string() << ": " << suite.maps.size() << " maps" << (cases.empty() ? "" : " and " + std::to_string(cases.size()) + " made cases")
              << ", seeds " << settings.seeds << std::endl;
  }
  if (settings.maps.empty()) throw fais::InputError("give --maps DIR... or --suite NAME");
  const std::vector<Team> teams = parse_teams(settings.teams);
  const std::vector<std::uint64_t> seeds = parse_seeds(settings.seeds);
  const fs::path out = fs::absolute(settings.out.empty() ? fs::path(settings.root) / "runs" / "eval" : fs::path(settings.out)).lexically_normal();
  fs::create_directories(out / "plots");

  struct MapCase {
    fs::path dir;
    std::string name;  ///< the folder's name, with "-gen" for made scenarios
    int agents = 0;
    bool generated = false;
    int cycles = 0;    ///< --cycles, or the map's kernel.timesteps (300 when it has none, as the kernel)
  };
  std::vector<MapCase> maps;
  std::set<std::string> names;
  for (const std::string& dir : settings.maps) {
    const fs::path folder = fs::absolute(dir).lexically_normal();
    const fais::World shipped = fais::gis::load_map_folder(folder);
    const int brigades = settings.agents >= 0 ? settings.agents : static_cast<int>(shipped.scenario.count(fais::AgentKind::kFireBrigade));
    // The kernel's own reading of kernel.timesteps (its default and checks), as fais run plays it.
    const int cycles = settings.cycles > 0 ? settings.cycles
                                           : fais::kernel::KernelConfig::from(fais::gis::load_map_config(folder, std::nullopt)).timesteps;
    for (const bool generated : {false, true}) {
      if (generated ? settings.scenarios == "shipped" : settings.scenarios == "generated") continue;
      MapCase m{folder, folder.filename().string() + (generated ? "-gen" : ""), brigades, generated, cycles};
      if (!names.insert(m.name).second) throw fais::InputError("--maps: two folders named '" + folder.filename().string() + "'");
      if (generated) {
        // One scenario per seed, made before any run: the same tournament, the same scenarios.
        fs::create_directories(out / "scenarios");
        for (const std::uint64_t seed : seeds) {
          fais::gis::ScenarioSpec spec;
          spec.seed = seed;
          const fais::Scenario made = fais::gis::make_scenario(shipped.map, shipped.scenario, spec);
          write_file(out / "scenarios" / (m.name + "-seed" + std::to_string(seed) + ".xml"), fais::gis::scenario_xml(made));
        }
      }
      maps.push_back(m);
    }
  }
  // The suite's made cases: a folder each (the map's config with the case's settings), and a
  // scenario per seed made before any run.
  for (const SuiteCase& c : cases) {
    const fs::path folder = out / "cases" / c.name;
    write_case_folder(c, settings.root, folder);
    const fais::World base = fais::gis::load_map_folder(folder);
    if (!names.insert(c.name).second) throw fais::InputError("suite case " + c.name + ": a map of the suite has that name");
    fs::create_directories(out / "scenarios");
    int brigades = -1;
    for (const std::uint64_t seed : seeds) {
      fais::gis::ScenarioSpec spec = c.scenario;
      spec.seed = seed;
      const fais::Scenario made = fais::gis::make_scenario(base.map, base.scenario, spec);
      brigades = static_cast<int>(made.count(fais::AgentKind::kFireBrigade));
      write_file(out / "scenarios" / (c.name + "-seed" + std::to_string(seed) + ".xml"), fais::gis::scenario_xml(made));
    }
    const int cycles = settings.cycles > 0 ? settings.cycles : fais::kernel::KernelConfig::from(fais::gis::load_map_config(folder, std::nullopt)).timesteps;
    maps.push_back(MapCase{folder, c.name, settings.agents >= 0 ? settings.agents : brigades, true, cycles});
  }

  std::ostringstream command;
  command << "./fais eval --teams " << settings.teams;
  if (!given.suite.empty()) {
    command << " --suite " << given.suite << " --seeds " << (given.seeds == "report" ? "report" : "tuning");
  } else {
    command << " --maps";
    for (const std::string& dir : settings.maps) command << ' ' << fs::relative(fs::absolute(dir), fs::absolute(settings.root)).generic_string();
    command << " --seeds " << settings.seeds;
  }
  if (settings.cycles > 0) command << " --cycles " << settings.cycles;
  if (settings.scenarios != "shipped") command << " --scenarios " << settings.scenarios;
  if (settings.agents >= 0) command << " --agents " << settings.agents;

  std::string cycles_text;
  for (const MapCase& m : maps) {
    if (!cycles_text.empty()) cycles_text += ", ";
    cycles_text += std::to_string(m.cycles) + " cycles on " + m.name;
  }
  const fs::path fais_run = fais::launch::sibling_executable("fais_run");
  const std::size_t total = maps.size() * seeds.size() * teams.size();
  std::cerr << "[eval] " << total << " runs: " << teams.size() << " teams x " << maps.size() << " maps x " << seeds.size()
            << " seeds, " << cycles_text << "; results in " << out.string() << std::endl;
  std::vector<RunOutcome> outcomes;
  std::vector<std::string> failures;
  std::size_t done = 0;
  double seconds_run = 0;
  std::size_t runs_timed = 0;
  // Map, then seed, then team: a tournament cut short still has every team on the seeds it reached.
  for (const MapCase& m : maps) {
    for (const std::uint64_t seed : seeds) {
      for (const Team& team : teams) {
        if (stopped()) throw fais::Error("interrupted; the complete runs are kept in " + out.string() + " and a new `fais eval` with the same folder goes on from there");
        ++done;
        const fs::path folder = run_folder(out, team.name, m.name, seed);
        std::optional<fs::path> record = settings.fresh ? std::nullopt : complete_record(folder);
        const std::string what = team.name + " on " + m.name + " seed " + std::to_string(seed);
        if (!record) {
          fs::remove_all(folder);
          fs::create_directories(folder);
          std::vector<std::string> args = {fais_run.string(), "--root", settings.root, "--runs", folder.string(), "--map", m.dir.string(),
                                           "--agents", std::to_string(m.agents), "--cycles", std::to_string(m.cycles),
                                           "--seed", std::to_string(seed)};
          if (m.generated) {
            args.insert(args.end(), {"--scenario", (out / "scenarios" / (m.name + "-seed" + std::to_string(seed) + ".xml")).string()});
          }
          args.insert(args.end(), team.run_args.begin(), team.run_args.end());
          const auto t0 = Clock::now();
          std::optional<fais::launch::Process> started;
          try {
            started.emplace("fais run", args, folder / "fais_run.log");
          } catch (const fais::Error& e) {
            // One run that cannot start is one failed run: the tournament goes on.
            failures.push_back(what + ": " + e.what());
            std::cerr << "[eval] " << done << "/" << total << " " << what << ": " << e.what() << std::endl;
            continue;
          }
          fais::launch::Process& run = *started;
          std::optional<fais::launch::ExitStatus> status;
          const auto deadline = t0 + std::chrono::seconds(settings.run_timeout_s);
          while (!status && !stopped() && Clock::now() < deadline) status = run.wait_until(std::min(deadline, Clock::now() + 200ms));
          if (!status) {
            run.stop(std::chrono::seconds(30));  // fais run stops its own processes first; then its record is whole
            if (stopped()) continue;  // the check at the loop's top says so
            failures.push_back(what + ": stopped after " + std::to_string(settings.run_timeout_s) + " s (" + (folder / "fais_run.log").string() + ")");
            std::cerr << "[eval] " << done << "/" << total << " " << what << ": timed out" << std::endl;
            continue;
          }
          const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
          seconds_run += seconds;
          ++runs_timed;
          record = complete_record(folder);
          if (status->code != 0 || !record) {
            failures.push_back(what + ": fais run failed (" + (folder / "fais_run.log").string() + ")");
            std::cerr << "[eval] " << done << "/" << total << " " << what << ": failed, see " << (folder / "fais_run.log").string() << std::endl;
            continue;
          }
        }
        outcomes.push_back(read_outcome(*record, team.name, m.name, seed));
        const double per_run = runs_timed > 0 ? seconds_run / static_cast<double>(runs_timed) : 0;
        std::cerr << "[eval] " << done << "/" << total << " " << what << ": score " << std::fixed << std::setprecision(4)
                  << outcomes.back().score << std::defaultfloat;
        if (runs_timed > 0) std::cerr << "; about " << minutes(per_run * static_cast<double>(total - done)) << " left";
        std::cerr << std::endl;
      }
    }
  }

  std::vector<std::string> map_names;
  for (const MapCase& m : maps) map_names.push_back(m.name);
  write_file(out / "runs.csv", runs_csv(outcomes, out));
  std::string page = results_markdown(outcomes, map_names, teams, seeds, command.str());
  if (!failures.empty()) {
    page += "\n## Runs that failed\n\n";
    for (const std::string& f : failures) page += "- " + f + "\n";
  }
  write_file(out / "results.md", page);
  for (const MapCase& m : maps) {
    const std::string data = score_curves(outcomes, m.name, teams);
    std::vector<std::string> columns;
    std::istringstream header(data.substr(0, data.find('\n')));
    std::string column;
    header >> column;  // "cycle"
    while (header >> column) columns.push_back(column);
    if (columns.empty()) continue;
    const fs::path data_file = out / "plots" / (m.name + ".dat");
    const fs::path script = out / "plots" / (m.name + ".gp");
    write_file(data_file, data);
    write_file(script, plot_script(m.name, data_file, out / "plots" / (m.name + ".png"), columns));
    const std::string gnuplot = "gnuplot '" + script.string() + "' 2>'" + (out / "plots" / (m.name + ".gnuplot.log")).string() + "'";
    if (std::system(gnuplot.c_str()) != 0) {
      std::cerr << "[eval] gnuplot failed on " << script.string() << " (its log is beside it); the table is written" << std::endl;
    }
  }
  std::cout << page;
  std::cerr << "[eval] results: " << (out / "results.md").string() << ", runs: " << (out / "runs.csv").string() << ", plots: "
            << (out / "plots").string() << std::endl;
  return failures.empty() ? 0 : 1;
}

}  // namespace fais::eval
