// `./fais run` end to end: the launcher validates the map, starts the gis, receives the whole
// map over DDS, leaves a run folder with run.json and logs, and stops what it started.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"
#include "run_to_end.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;

constexpr int kCycles = 7;

std::vector<std::string> run_argv(const std::filesystem::path& map, const std::filesystem::path& runs, int cycles = kCycles) {
  return {FAIS_RUN_EXE, "--root", FAIS_SOURCE_DIR, "--map", map.string(), "--runs", runs.string(), "--domain",
          std::to_string(fais_test::private_domain()), "--cycles", std::to_string(cycles), "--agents", "0"};
}

TEST_CASE("fais run brings up gis and kernel on the test map and leaves a readable run record", "[e2e][run]") {
  const fais_test::ScratchDir dir("run");
  Process run("fais_run", run_argv(fais_test::bundled_map("test"), dir / "runs"), dir / "run.log");
  const auto exit = run.wait_until(std::chrono::steady_clock::now() + 90s);
  const std::string log = read_file(dir / "run.log");
  INFO("fais_run output:\n" << log);
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  REQUIRE_THAT(log, Catch::Contains("[fais] run finished"));

  std::vector<std::filesystem::path> folders;
  for (const auto& e : std::filesystem::directory_iterator(dir / "runs")) folders.push_back(e.path());
  REQUIRE(folders.size() == 1);
  REQUIRE_THAT(folders[0].filename().string(), Catch::StartsWith("test-"));
  const auto record = nlohmann::json::parse(read_file(folders[0] / "run.json"));
  CHECK(record["status"] == "complete");
  CHECK(record["exit_code"] == 0);
  CHECK(record["map"]["buildings"] == 37);
  CHECK(record["map"]["roads"] == 58);
  REQUIRE(record["processes"].size() == 3);
  for (const char* name : {"gis", "kernel", "firesim"}) {
    INFO(name);
    const auto p = std::find_if(record["processes"].begin(), record["processes"].end(), [&](const auto& e) { return e["name"] == name; });
    REQUIRE(p != record["processes"].end());
    CHECK((*p)["exit"] == "exit code 0");
  }
  CHECK(record["score"]["cycles"] == kCycles);
  CHECK_THAT(read_file(folders[0] / "gis.log"), Catch::Contains("serving map test"));
  REQUIRE_THAT(log, Catch::Contains("final after 7 cycles: building damage score"));
  // The test map's scenario fire burns: the fire simulator's updates reached the kernel's score.
  CHECK(record["score"]["building_damage_score"].get<double>() < 1.0);
  CHECK(record["score"]["buildings_on_fire"].get<int>() >= 1);

  // The kernel's record: one row per cycle, readable with the record's own reader.
  const auto cycles = fais::kernel::RunRecord::read_cycles(folders[0] / "run.sqlite");
  REQUIRE(cycles.size() == kCycles);
  CHECK(cycles.back().cycle == kCycles);
  CHECK(fais::kernel::RunRecord::read_run(folders[0] / "run.sqlite").at("status") == "complete");
}

TEST_CASE("fais run exits 2 on a missing map and starts nothing", "[e2e][run][bad-input]") {
  const fais_test::ScratchDir dir("run_bad");
  Process run("fais_run", run_argv(dir / "no_such_map", dir / "runs"), dir / "run.log");
  const auto exit = run.wait_until(std::chrono::steady_clock::now() + 30s);
  INFO("fais_run output:\n" << read_file(dir / "run.log"));
  REQUIRE(exit.has_value());
  REQUIRE(exit->code == 2);
  REQUIRE_THAT(read_file(dir / "run.log"), Catch::Contains("no_such_map"));
  REQUIRE_FALSE(std::filesystem::exists(dir / "runs"));
}

}  // namespace

namespace {

/// A whole run of `map` for 30 cycles (no agents), with `extra` options; its kernel cycle table.
/// run.json must record `seed` as the run's seed.
std::vector<fais::kernel::CycleRow> cycles_of_run(const fais_test::ScratchDir& dir, const std::string& tag,
                                                  const std::filesystem::path& map, std::vector<std::string> extra,
                                                  std::uint64_t seed) {
  auto argv = run_argv(map, dir / tag, 30);
  argv.insert(argv.end(), extra.begin(), extra.end());
  const auto folder = fais_test::run_to_end(argv, dir / (tag + ".log"), dir / tag, 90s);
  const auto record = nlohmann::json::parse(read_file(folder / "run.json"));
  CHECK(record["options"]["seed"].get<std::uint64_t>() == seed);
  return fais::kernel::RunRecord::read_cycles(folder / "run.sqlite");
}

}  // namespace

TEST_CASE("fais run --seed S plays the world of random.seed S: the same record, and another seed another city",
          "[e2e][run][seed]") {
  // Sakae draws floors and materials from random.seed (gis.cfg), so the seed changes the city.
  constexpr std::uint64_t kSeed = 11;
  const fais_test::ScratchDir dir("run_seed");
  const std::filesystem::path copy = dir / "sakae";
  std::filesystem::copy(fais_test::bundled_map("sakae"), copy, std::filesystem::copy_options::recursive);
  const std::filesystem::path common = copy / "config" / "common.cfg";
  std::string cfg = read_file(common);
  const auto at = cfg.find("random.seed");
  REQUIRE(at != std::string::npos);
  cfg.replace(at, cfg.find('\n', at) - at, "random.seed: " + std::to_string(kSeed));
  { std::ofstream(common, std::ios::trunc) << cfg; }

  const auto by_option = cycles_of_run(dir, "option", fais_test::bundled_map("sakae"), {"--seed", std::to_string(kSeed)}, kSeed);
  const auto by_config = cycles_of_run(dir, "config", copy, {}, kSeed);
  const auto other = cycles_of_run(dir, "other", fais_test::bundled_map("sakae"), {"--seed", std::to_string(kSeed + 1)}, kSeed + 1);

  REQUIRE(by_option.size() == 30);
  REQUIRE(by_config.size() == by_option.size());
  for (std::size_t i = 0; i < by_option.size(); ++i) {
    INFO("cycle " << by_option[i].cycle);
    CHECK(by_option[i].building_damage_score == by_config[i].building_damage_score);
    CHECK(by_option[i].buildings_on_fire == by_config[i].buildings_on_fire);
  }
  CHECK(other.back().building_damage_score != by_option.back().building_damage_score);
}
