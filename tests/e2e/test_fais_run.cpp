// `./fais run` end to end: the launcher validates the map, starts the gis, receives the whole
// map over DDS, leaves a run folder with run.json and logs, and stops what it started.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;

constexpr int kCycles = 7;

std::vector<std::string> run_argv(const std::filesystem::path& map, const std::filesystem::path& runs) {
  return {FAIS_RUN_EXE, "--root", FAIS_SOURCE_DIR, "--map", map.string(), "--runs", runs.string(), "--domain",
          std::to_string(fais_test::private_domain()), "--cycles", std::to_string(kCycles)};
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
