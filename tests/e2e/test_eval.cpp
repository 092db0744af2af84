// `./fais eval` end to end: a small tournament on the test map (two teams, two seeds, the whole
// system per run), its table built from the runs' records, a plot, and a second call on the same
// folder that reads the runs instead of running them and writes the same table.

#include <catch2/catch.hpp>

#include <chrono>
#include <iomanip>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "e2e.hpp"
#include "fais/process/process.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;

std::vector<std::string> eval_argv(const std::filesystem::path& out) {
  return {FAIS_EVAL_EXE, "--root", FAIS_SOURCE_DIR, "--teams", "null,b0", "--maps", fais_test::bundled_map("test").string(),
          "--seeds", "1-2", "--cycles", "12", "--out", out.string()};
}

std::string fixed4(double v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4) << v;
  return out.str();
}

}  // namespace

TEST_CASE("fais eval runs every team on every seed and tables the records, and run again reads them", "[e2e][eval]") {
  const fais_test::ScratchDir dir("eval");
  const auto out = dir / "results";
  const std::vector<std::string> env = {"FAIS_DOMAIN=" + std::to_string(fais_test::private_domain())};
  {
    Process eval("fais_eval", eval_argv(out), dir / "eval.log", env);
    const auto exit = eval.wait_until(std::chrono::steady_clock::now() + 240s);
    INFO("fais_eval output:\n" << read_file(dir / "eval.log"));
    REQUIRE(exit.has_value());
    REQUIRE(exit->ok());
  }
  const std::string log = read_file(dir / "eval.log");
  CHECK_THAT(log, Catch::Contains("[eval] 4/4 b0 on test seed 2: score"));

  // runs.csv: one line per run, each score the one its record's summary says.
  std::map<std::string, std::vector<double>> scores;
  const auto lines = fais_test::lines_of(read_file(out / "runs.csv"));
  REQUIRE(lines.size() == 5);
  CHECK(lines[0] == "team,map,seed,building_damage_score,burnt_ratio,status,record");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> f;
    std::stringstream row(lines[i]);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    REQUIRE(f.size() == 7);
    CHECK(f[5] == "complete");
    const auto summary = nlohmann::json::parse(read_file(out / f[6] / "summary.json"));
    CHECK(std::stod(f[3]) == Approx(summary["building_damage_score"].get<double>()).margin(1e-6));
    CHECK(summary["cycles"] == 12);
    scores[f[0]].push_back(std::stod(f[3]));
  }
  REQUIRE(scores["null"].size() == 2);
  REQUIRE(scores["b0"].size() == 2);

  // The table's means are the runs' means.
  const std::string md = read_file(out / "results.md");
  INFO(md);
  for (const auto& [team, s] : scores) {
    CHECK_THAT(md, Catch::Contains("| " + team + " | " + fixed4((s[0] + s[1]) / 2) + " +- "));
  }
  CHECK_THAT(md, Catch::Contains("## test"));
  const std::string png = read_file(out / "plots" / "test.png");
  REQUIRE(png.size() > 1000);
  CHECK(png.substr(1, 3) == "PNG");

  // Again on the same folder: nothing is run (the records stay as they were), the same table.
  std::map<std::filesystem::path, std::filesystem::file_time_type> record_times;
  for (const auto& team : {"null", "b0"}) {
    for (const auto& seed : {"test-seed1", "test-seed2"}) {
      const auto folder = out / "runs" / team / seed;
      record_times[folder] = std::filesystem::last_write_time(folder);
    }
  }
  {
    Process again("fais_eval", eval_argv(out), dir / "again.log", env);
    const auto exit = again.wait_until(std::chrono::steady_clock::now() + 60s);
    INFO("second fais_eval output:\n" << read_file(dir / "again.log"));
    REQUIRE(exit.has_value());
    REQUIRE(exit->ok());
  }
  CHECK(read_file(out / "results.md") == md);
  for (const auto& [folder, time] : record_times) {
    INFO(folder);
    CHECK(std::filesystem::last_write_time(folder) == time);  // not run again
  }
}

TEST_CASE("fais eval refuses a team it does not have, naming it", "[e2e][eval]") {
  const fais_test::ScratchDir dir("eval-bad");
  std::vector<std::string> argv = eval_argv(dir / "out");
  argv[4] = "null,fais-without-radio";
  Process eval("fais_eval", argv, dir / "eval.log");
  const auto exit = eval.wait_until(std::chrono::steady_clock::now() + 30s);
  REQUIRE(exit.has_value());
  CHECK(exit->code == 2);
  CHECK_THAT(read_file(dir / "eval.log"), Catch::Contains("no team 'fais-without-radio'"));
}
