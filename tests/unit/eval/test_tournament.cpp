// fais::eval: team names to `fais run` options, seeds, a run's outcome from its record, and the
// results table (standings, gap closed) and plot data built from outcomes only.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "fais/core/error.hpp"
#include "fais/eval/scheduler.hpp"
#include "fais/eval/tournament.hpp"
#include "fais/kernel/run_record.hpp"

namespace {

namespace fs = std::filesystem;
using fais::eval::RunOutcome;

RunOutcome outcome(const std::string& team, const std::string& map, std::uint64_t seed, double score, std::vector<double> curve = {}) {
  RunOutcome o;
  o.team = team;
  o.map = map;
  o.seed = seed;
  o.score = score;
  o.burnt_ratio = 1.0 - score;
  o.status = "complete";
  o.score_by_cycle = std::move(curve);
  return o;
}

fs::path temp_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fais-eval-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("team names become fais run options, noise and ablations included", "[eval]") {
  CHECK(fais::eval::parse_team("null").run_args == std::vector<std::string>{"--team", "null"});
  CHECK(fais::eval::parse_team("b2").run_args == std::vector<std::string>{"--team", "b2"});
  CHECK(fais::eval::parse_team("fais-without-traffic").run_args == std::vector<std::string>{"--team", "fais", "--without", "traffic"});
  CHECK(fais::eval::parse_team("fais-noise").run_args == std::vector<std::string>{"--team", "fais", "--noise", "0.2/0.2"});
  CHECK(fais::eval::parse_team("fais-without-station-noise").run_args ==
        std::vector<std::string>{"--team", "fais", "--without", "station", "--noise", "0.2/0.2"});
  CHECK_THROWS_WITH(fais::eval::parse_team("fais-without-radio"), Catch::Contains("no team 'fais-without-radio'"));
  CHECK(fais::eval::parse_team("b3").run_args == std::vector<std::string>{"--team", "b3"});
  CHECK_THROWS_WITH(fais::eval::parse_teams("b0,fais,b0"), Catch::Contains("'b0' is named twice"));
  CHECK(fais::eval::parse_teams(" null , fais ").size() == 2);
}

TEST_CASE("TEAM@FILE: a team with FILE as its brigades' settings, named by the file's stem", "[eval]") {
  const fs::path dir = temp_folder("variant");
  std::ofstream(dir / "wide.cfg") << "fais.brigade.search.per-fire: 3\n";
  const std::string file = (dir / "wide.cfg").string();
  const auto team = fais::eval::parse_team("fais@" + file);
  CHECK(team.name == "fais@wide");
  CHECK(team.run_args == std::vector<std::string>{"--team", "fais", "--brigade-config", file});
  const auto noisy = fais::eval::parse_team("fais@" + file + "-noise");
  CHECK(noisy.name == "fais@wide-noise");
  CHECK(noisy.run_args == std::vector<std::string>{"--team", "fais", "--brigade-config", file, "--noise", "0.2/0.2"});
  CHECK_THROWS_WITH(fais::eval::parse_team("fais@" + (dir / "none.cfg").string()), Catch::Contains("no settings file"));
  CHECK_THROWS_WITH(fais::eval::parse_team("fais@"), Catch::Contains("no settings file after '@'"));
  CHECK_THROWS_WITH(fais::eval::parse_teams("fais@" + file + ",fais@" + file), Catch::Contains("'fais@wide' is named twice"));
  // A variant with station.* keys (its own or included) is the station's settings too.
  std::ofstream(dir / "station-part.cfg") << "station.infernos-last: true\n";
  std::ofstream(dir / "both.cfg") << "!include station-part.cfg\nfais.brigade.infernos-last: true\n";
  const std::string both = (dir / "both.cfg").string();
  CHECK(fais::eval::parse_team("fais@" + both).run_args ==
        std::vector<std::string>{"--team", "fais", "--brigade-config", both, "--station-config", both});
  fs::remove_all(dir);
}

TEST_CASE("seeds are ranges and lists, each once", "[eval]") {
  CHECK(fais::eval::parse_seeds("1-5") == std::vector<std::uint64_t>{1, 2, 3, 4, 5});
  CHECK(fais::eval::parse_seeds("7,1-2") == std::vector<std::uint64_t>{7, 1, 2});
  CHECK_THROWS_WITH(fais::eval::parse_seeds("5-1"), Catch::Contains("'5-1' runs backwards"));
  CHECK_THROWS_WITH(fais::eval::parse_seeds("1,x"), Catch::Contains("'x' is not a seed"));
  CHECK_THROWS_WITH(fais::eval::parse_seeds("1-3,2"), Catch::Contains("seed 2 is named twice"));
}

TEST_CASE("mean and sample standard deviation", "[eval]") {
  const auto s = fais::eval::spread_of({0.5, 0.7, 0.9});
  CHECK(s.mean == Approx(0.7));
  CHECK(s.sd == Approx(0.2));  // sqrt((0.04 + 0 + 0.04) / 2)
  CHECK(fais::eval::spread_of({0.3}).sd == 0.0);
}

TEST_CASE("standings rank by mean score and measure the gap closed from null to the best", "[eval]") {
  const std::vector<RunOutcome> runs = {
      outcome("null", "sakae", 1, 0.4), outcome("null", "sakae", 2, 0.6),  // mean 0.5
      outcome("b0", "sakae", 1, 0.8),   outcome("b0", "sakae", 2, 0.8),    // mean 0.8
      outcome("fais", "sakae", 1, 0.9), outcome("fais", "sakae", 2, 0.7),  // mean 0.8: tie, given after b0
      outcome("b2", "sakae", 1, 0.9),   outcome("b2", "sakae", 2, 0.9),    // mean 0.9, best
      outcome("b0", "kobe", 1, 0.1),
  };
  const auto teams = fais::eval::parse_teams("null,b0,fais,b2");
  const auto table = fais::eval::standings(runs, "sakae", teams);
  REQUIRE(table.size() == 4);
  CHECK(table[0].team == "b2");
  CHECK(table[1].team == "b0");
  CHECK(table[2].team == "fais");
  CHECK(table[3].team == "null");
  CHECK(*table[0].gap_closed == Approx(1.0));
  CHECK(*table[1].gap_closed == Approx(0.75));  // (0.8 - 0.5) / (0.9 - 0.5)
  CHECK(*table[3].gap_closed == Approx(0.0));
  CHECK(table[2].score.sd == Approx(0.1414).epsilon(0.001));
  // Without null there is no gap to close.
  const auto kobe = fais::eval::standings(runs, "kobe", teams);
  REQUIRE(kobe.size() == 1);
  CHECK_FALSE(kobe[0].gap_closed.has_value());
  const std::string md = fais::eval::results_markdown(runs, {"sakae", "kobe"}, teams, {1, 2}, "./fais eval ...");
  CHECK(md.find("| 1 | b2 | 0.9000 +- 0.0000 | 0.1000 +- 0.0000 | 100.0% | 2/2 | 2 |") != std::string::npos);
  CHECK(md.find("| 2 | b0 | 0.8000 +- 0.0000 | 0.2000 +- 0.0000 | 75.0% | - | 2 |") != std::string::npos);
  // Seeds on which a team beat b0: fais 0.9 > 0.8 on seed 1, 0.7 < 0.8 on seed 2.
  CHECK(table[2].beats_b0 == std::pair(1, 2));
  CHECK_FALSE(table[1].beats_b0.has_value());
  // Over both maps: damage / the best baseline's per map (b2's 0.1 on sakae, b0's 0.9 on kobe).
  CHECK(md.find("## Over all maps") != std::string::npos);
  const auto summary = fais::eval::suite_summary(runs, {"sakae", "kobe"}, teams);
  const auto fais_row = std::find_if(summary.begin(), summary.end(), [](const auto& r) { return r.team == "fais"; });
  REQUIRE(fais_row != summary.end());
  CHECK(fais_row->maps == 1);
  CHECK(fais_row->mean_damage == Approx(0.2));
  CHECK(*fais_row->damage_over_best_baseline == Approx(2.0));  // 0.2 against b2's 0.1
  CHECK(fais_row->first == 0);
  const auto b0_row = std::find_if(summary.begin(), summary.end(), [](const auto& r) { return r.team == "b0"; });
  CHECK(b0_row->maps == 2);
  CHECK(b0_row->first == 1);  // kobe: it played alone
  CHECK(*b0_row->damage_over_best_baseline == Approx((2.0 + 1.0) / 2));
  CHECK(md.find("plots/kobe.png") != std::string::npos);
  CHECK(md.find("cannot tell teams apart") == std::string::npos);  // b0 0.8 against b2 0.9
  std::vector<RunOutcome> level = runs;
  for (RunOutcome& o : level) o.score = o.team == "null" ? 0.5 : 0.9;
  CHECK(fais::eval::results_markdown(level, {"sakae"}, teams, {1, 2}, "x").find("within 0.0000 of the others here: this scenario cannot tell teams apart") != std::string::npos);
  // The same outcomes, the same page.
  CHECK(md == fais::eval::results_markdown(runs, {"sakae", "kobe"}, teams, {1, 2}, "./fais eval ..."));
}

TEST_CASE("score curves average the seeds per cycle and carry a short run's last score", "[eval]") {
  const std::vector<RunOutcome> runs = {outcome("b0", "sakae", 1, 0.5, {1.0, 0.8, 0.5}), outcome("b0", "sakae", 2, 0.7, {1.0, 0.7}),
                                        outcome("fais", "sakae", 1, 0.9, {1.0, 0.9, 0.9})};
  const std::string data = fais::eval::score_curves(runs, "sakae", fais::eval::parse_teams("null,b0,fais"));
  CHECK(data == "cycle b0 fais\n1 1.000000 1.000000\n2 0.750000 0.900000\n3 0.600000 0.900000\n");
  const std::string gp = fais::eval::plot_script("sakae", "/o/sakae.dat", "/o/sakae.png", {"b0", "fais"});
  CHECK(gp.find("using 1:3 with lines linewidth 2 linecolor rgb '#e41a1c' dashtype 1 title 'fais'") != std::string::npos);
}

TEST_CASE("a run's outcome is read from its record, and a broken record is named", "[eval]") {
  const fs::path dir = temp_folder("outcome");
  {
    auto record = fais::kernel::RunRecord::create(dir / "run.sqlite");
    for (int c = 1; c <= 3; ++c) {
      record.begin_cycle(c);
      fais::kernel::CycleRow row;
      row.cycle = c;
      row.building_damage_score = 1.0 - 0.1 * c;
      record.add_cycle(row);
      record.commit_cycle();
    }
    record.close();
  }
  std::ofstream(dir / "summary.json") << R"({"status": "complete", "building_damage_score": 0.7, "burnt_ratio": 0.25})";
  const RunOutcome o = fais::eval::read_outcome(dir, "fais", "sakae", 3);
  CHECK(o.score == 0.7);
  CHECK(o.burnt_ratio == 0.25);
  CHECK(o.status == "complete");
  REQUIRE(o.score_by_cycle.size() == 3);
  CHECK(o.score_by_cycle[2] == Approx(0.7));
  CHECK(fais::eval::runs_csv({o}, dir.parent_path()) ==
        "team,map,seed,building_damage_score,burnt_ratio,status,record\nfais,sakae,3,0.700000,0.250000,complete," +
            dir.filename().string() + "\n");

  std::ofstream(dir / "summary.json") << R"({"status": "complete"})";
  CHECK_THROWS_WITH(fais::eval::read_outcome(dir, "fais", "sakae", 3), Catch::Contains("summary.json") && Catch::Contains("building_damage_score"));
  fs::remove(dir / "summary.json");
  CHECK_THROWS_WITH(fais::eval::read_outcome(dir, "fais", "sakae", 3), Catch::Contains("cannot be read"));
  fs::remove_all(dir);
}

TEST_CASE("a tournament reads again only a run that went to its end, the latest of several", "[eval]") {
  const fs::path folder = temp_folder("reuse");
  auto record = [&](const std::string& name, const std::string& status) {
    fs::create_directories(folder / name);
    std::ofstream(folder / name / "run.sqlite") << "";
    std::ofstream(folder / name / "summary.json") << R"({"status": ")" + status + R"("})";
  };
  CHECK_FALSE(fais::eval::complete_record(folder / "none"));
  record("kobe-20261225-070000-1", "complete");
  record("kobe-20261225-080000-2", "interrupted");  // stopped midway, later: no result
  fs::create_directories(folder / "kobe-20261225-090000-3");  // started, no summary yet
  const auto found = fais::eval::complete_record(folder);
  REQUIRE(found);
  CHECK(found->filename() == "kobe-20261225-070000-1");
  record("kobe-20261225-100000-4", "complete");
  CHECK(fais::eval::complete_record(folder)->filename() == "kobe-20261225-100000-4");
  fs::remove_all(folder / "kobe-20261225-070000-1");
  fs::remove_all(folder / "kobe-20261225-100000-4");
  CHECK_FALSE(fais::eval::complete_record(folder));  // only the interrupted one
}
