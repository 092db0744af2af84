// fais::kernel::RunRecord: the per-run SQLite database. Round trips of every table, one
// transaction per cycle (committed cycles survive a crash, open ones are invisible), the
// determinism dump, and the sqlite3 shell reading the file while the record is open.

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "../common/temp_dir.hpp"
#include "fais/core/error.hpp"
#include "fais/kernel/run_record.hpp"

namespace {

using Catch::Matchers::Contains;
using fais::kernel::AgentStateRow;
using fais::kernel::BuildingChangeRow;
using fais::kernel::CommandRow;
using fais::kernel::CycleRow;
using fais::kernel::EventRow;
using fais::kernel::MessageRow;
using fais::kernel::RecordCounts;
using fais::kernel::Recorded;
using fais::kernel::RunRecord;
using fais_test::TempDir;

constexpr const char* kShell = "/usr/bin/sqlite3";

CycleRow cycle_row(int cycle) {
  return CycleRow{cycle, 0.9875, 0.0125, 3, 1, 48, 2, 1, 1.5, 250.25, 12.0, 0.75, 264.5};
}
const BuildingChangeRow kChange{247, 2, 412.5};
const AgentStateRow kAgent{1001, 255, 123456, -7890, 9800, 12, 7500, "extinguishing"};
const CommandRow kAccepted{1001, "01.0f.aa.bb|0.0.1.3", "extinguish", "target=247 water_l=500", true, ""};
const CommandRow kRejected{1002, "01.0f.aa.cc|0.0.1.3", "move", "path=255,256", false, "path not connected"};
const MessageRow kMessage{1001, 1, 64, "delivered", 9, 8, 1};
const EventRow kJoin{"join", 1001, "brigade.1"};
const EventRow kTimeout{"timeout", 1002, "no command within 1000 ms"};

// A small run: setup (cycle 0) with a join, then cycles 1..n with one row of every kind.
void record_cycles(RunRecord& sut, int cycles) {
  sut.begin_cycle(0);
  sut.add_event(kJoin);
  sut.commit_cycle();
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    sut.begin_cycle(cycle);
    sut.add_building_change(kChange);
    sut.add_agent_state(kAgent);
    sut.add_command(kAccepted);
    sut.add_command(kRejected);
    sut.add_message(kMessage);
    sut.add_cycle(cycle_row(cycle));
    sut.commit_cycle();
  }
}

std::string shell_output(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  REQUIRE(::pclose(pipe) == 0);
  return out;
}

std::string shell_query(const std::filesystem::path& file, const std::string& sql) {
  return shell_output(std::string(kShell) + " '" + file.string() + "' \"" + sql + "\" 2>&1");
}

TEST_CASE("RunRecord reads back every table as it was written", "[unit][kernel][record]") {
  const TempDir dir("record_round_trip");
  const auto file = dir / "run.sqlite";
  const std::map<std::string, std::string> kRun{{"seed", "42"}, {"map", "test"}, {"status", "finished"}};
  const RecordCounts kCounts{3, 1, 1, 1, 2, 1, 2, 2};
  const fais::kernel::IgnitionRow kScenarioFire{250, "scenario", -1};
  const fais::kernel::IgnitionRow kExplosion{251, "gas_station", 248};

  {
    RunRecord sut = RunRecord::create(file);
    sut.set_run("seed", "42");
    sut.set_run("map", "test");
    sut.set_run("status", "running");
    record_cycles(sut, 1);
    sut.begin_cycle(2);
    sut.add_event(kTimeout);
    sut.add_ignition(2, kExplosion);
    sut.add_ignition(0, kScenarioFire);  // the scenario's fires come with a later update
    REQUIRE_THROWS_WITH(sut.add_ignition(3, kExplosion), Contains("add_ignition for cycle 3 while cycle 2 is open"));
    sut.commit_cycle();
    sut.set_run("status", "finished");
  }

  REQUIRE(RunRecord::read_run(file) == kRun);
  REQUIRE(RunRecord::read_cycles(file) == std::vector<CycleRow>{cycle_row(1)});
  REQUIRE(RunRecord::read_building_changes(file) == std::vector<Recorded<BuildingChangeRow>>{{1, kChange}});
  REQUIRE(RunRecord::read_agent_states(file) == std::vector<Recorded<AgentStateRow>>{{1, kAgent}});
  REQUIRE(RunRecord::read_commands(file) == std::vector<Recorded<CommandRow>>{{1, kAccepted}, {1, kRejected}});
  REQUIRE(RunRecord::read_messages(file) == std::vector<Recorded<MessageRow>>{{1, kMessage}});
  REQUIRE(RunRecord::read_events(file) == std::vector<Recorded<EventRow>>{{0, kJoin}, {2, kTimeout}});
  REQUIRE(RunRecord::read_ignitions(file) ==
          std::vector<Recorded<fais::kernel::IgnitionRow>>{{0, kScenarioFire}, {2, kExplosion}});
  REQUIRE(RunRecord::count_rows(file) == kCounts);
}

TEST_CASE("RunRecord stores a NaN score as NULL and reads it back as NaN", "[unit][kernel][record]") {
  const TempDir dir("record_nan");
  const auto file = dir / "run.sqlite";
  CycleRow row = cycle_row(1);
  row.building_damage_score = std::numeric_limits<double>::quiet_NaN();

  {
    RunRecord sut = RunRecord::create(file);
    sut.begin_cycle(1);
    sut.add_cycle(row);
    sut.commit_cycle();
  }

  const auto cycles = RunRecord::read_cycles(file);
  REQUIRE(cycles.size() == 1);
  REQUIRE(std::isnan(cycles[0].building_damage_score));
  REQUIRE(shell_query(file, "select count(*) from cycle where building_damage_score is null") == "1\n");
}

TEST_CASE("RunRecord::create fails naming the file when it already exists", "[unit][kernel][record]") {
  const TempDir dir("record_exists");
  const auto file = dir / "run.sqlite";
  RunRecord first = RunRecord::create(file);
  first.begin_cycle(1);
  first.add_cycle(cycle_row(1));
  first.commit_cycle();

  REQUIRE_THROWS_WITH(RunRecord::create(file), Contains(file.string()) && Contains("already exists"));
  first.close();
  REQUIRE_THROWS_WITH(RunRecord::create(file), Contains(file.string()) && Contains("already exists"));
  REQUIRE(RunRecord::read_cycles(file).size() == 1);
}

TEST_CASE("RunRecord::create fails naming the file when its folder does not exist", "[unit][kernel][record]") {
  const TempDir dir("record_no_folder");
  const auto file = dir / "missing" / "run.sqlite";

  REQUIRE_THROWS_AS(RunRecord::create(file), fais::Error);
  REQUIRE_THROWS_WITH(RunRecord::create(file), Contains(file.string()) && Contains("cannot create"));
  REQUIRE_FALSE(std::filesystem::exists(file));
}

TEST_CASE("RunRecord::create fails naming the file when a journal of it is left over", "[unit][kernel][record]") {
  const TempDir dir("record_leftover");
  const auto file = dir / "run.sqlite";
  fais_test::write_text(dir / "run.sqlite-wal", "an earlier run's journal");

  REQUIRE_THROWS_WITH(RunRecord::create(file), Contains(file.string()) && Contains("leftover run.sqlite-wal"));
  REQUIRE_FALSE(std::filesystem::exists(file));
}

TEST_CASE("RunRecord shows a committed cycle to a second connection before it is closed", "[unit][kernel][record]") {
  const TempDir dir("record_live");
  const auto file = dir / "run.sqlite";
  const RecordCounts kCounts{1, 2, 2, 2, 4, 2, 1, 0};
  RunRecord sut = RunRecord::create(file);
  sut.set_run("seed", "7");

  record_cycles(sut, 2);

  REQUIRE(sut.open_cycle() == std::nullopt);
  REQUIRE(RunRecord::count_rows(file) == kCounts);
  REQUIRE(RunRecord::read_cycles(file) == std::vector<CycleRow>{cycle_row(1), cycle_row(2)});
  REQUIRE(RunRecord::read_run(file).at("seed") == "7");
}

TEST_CASE("RunRecord hides an open cycle from readers until it is committed", "[unit][kernel][record]") {
  const TempDir dir("record_open_cycle");
  const auto file = dir / "run.sqlite";
  RunRecord sut = RunRecord::create(file);
  record_cycles(sut, 1);

  sut.begin_cycle(2);
  sut.add_agent_state(kAgent);
  sut.add_command(kAccepted);
  sut.add_cycle(cycle_row(2));
  sut.set_run("status", "running");

  REQUIRE(sut.open_cycle() == 2);
  REQUIRE(RunRecord::read_cycles(file) == std::vector<CycleRow>{cycle_row(1)});
  REQUIRE(RunRecord::count_rows(file).agent_state == 1);
  REQUIRE(RunRecord::read_run(file).empty());
  REQUIRE(shell_query(file, "select count(*) from command") == "2\n");

  sut.commit_cycle();

  REQUIRE(RunRecord::read_cycles(file) == std::vector<CycleRow>{cycle_row(1), cycle_row(2)});
  REQUIRE(RunRecord::count_rows(file).agent_state == 2);
  REQUIRE(RunRecord::read_run(file).at("status") == "running");
}

TEST_CASE("RunRecord keeps committed cycles when the process is killed without closing", "[unit][kernel][record]") {
  const TempDir dir("record_crash");
  const auto file = dir / "run.sqlite";
  constexpr int kCommittedCycles = 3;

  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The child never returns into Catch2: it records, leaves a cycle open and dies by SIGKILL,
    // so no destructor, close or checkpoint runs.
    try {
      RunRecord record = RunRecord::create(file);
      record.set_run("status", "running");
      record_cycles(record, kCommittedCycles);
      record.begin_cycle(kCommittedCycles + 1);
      record.add_cycle(cycle_row(kCommittedCycles + 1));
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
    }
    ::_exit(1);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(WTERMSIG(status) == SIGKILL);

  const auto cycles = RunRecord::read_cycles(file);
  REQUIRE(cycles.size() == kCommittedCycles);
  REQUIRE(cycles.back() == cycle_row(kCommittedCycles));
  REQUIRE(RunRecord::count_rows(file).command == 2 * kCommittedCycles);
  REQUIRE(RunRecord::read_run(file).at("status") == "running");
  REQUIRE(shell_query(file, "select max(cycle) from cycle") == std::to_string(kCommittedCycles) + "\n");
}

TEST_CASE("RunRecord rejects calls out of protocol and keeps what it recorded", "[unit][kernel][record]") {
  const TempDir dir("record_protocol");
  const auto file = dir / "run.sqlite";
  RunRecord sut = RunRecord::create(file);
  record_cycles(sut, 1);

  REQUIRE_THROWS_WITH(sut.add_command(kAccepted), Contains(file.string()) && Contains("outside a cycle"));
  REQUIRE_THROWS_WITH(sut.commit_cycle(), Contains("outside a cycle"));
  sut.begin_cycle(2);
  REQUIRE_THROWS_WITH(sut.begin_cycle(3), Contains("while cycle 2 is open"));
  REQUIRE_THROWS_WITH(sut.add_cycle(cycle_row(3)), Contains("add_cycle for cycle 3"));
  sut.add_cycle(cycle_row(2));
  REQUIRE_THROWS_WITH(sut.add_cycle(cycle_row(2)), Contains("add_cycle") && Contains("UNIQUE"));
  sut.close();

  REQUIRE_THROWS_WITH(sut.begin_cycle(4), Contains("after close"));
  REQUIRE(RunRecord::read_cycles(file) == std::vector<CycleRow>{cycle_row(1), cycle_row(2)});
}

TEST_CASE("RunRecord commits the open cycle when destroyed and leaves one self-contained file",
          "[unit][kernel][record]") {
  const TempDir dir("record_destroy");
  const auto file = dir / "run.sqlite";
  const std::string kUserVersion = "2\n";
  const std::string kJournalMode = "delete\n";

  {
    RunRecord sut = RunRecord::create(file);
    record_cycles(sut, 1);
    sut.begin_cycle(2);
    sut.add_cycle(cycle_row(2));
    RunRecord moved = std::move(sut);
    REQUIRE(moved.open_cycle() == 2);
  }

  REQUIRE(RunRecord::read_cycles(file).size() == 2);
  REQUIRE_FALSE(std::filesystem::exists(dir / "run.sqlite-wal"));
  REQUIRE(shell_query(file, "pragma user_version") == kUserVersion);
  REQUIRE(shell_query(file, "pragma journal_mode") == kJournalMode);
}

TEST_CASE("RunRecord dump is equal for identical recordings and differs when one value does",
          "[unit][kernel][record]") {
  const TempDir dir("record_dump");
  const auto make = [&](const std::string& name, double temperature_c, double total_ms) {
    const auto file = dir / name;
    RunRecord sut = RunRecord::create(file);
    sut.set_run("start", name);
    record_cycles(sut, 2);
    sut.begin_cycle(3);
    sut.add_building_change(BuildingChangeRow{kChange.building, kChange.fieryness, temperature_c});
    CycleRow row = cycle_row(3);
    row.total_ms = total_ms;
    sut.add_cycle(row);
    sut.add_command(CommandRow{kAccepted.agent, name, kAccepted.kind, kAccepted.detail, true, ""});
    return file;
  };
  const auto first = make("a.sqlite", 500.0, 100.0);
  const auto same_but_timing_and_sender = make("b.sqlite", 500.0, 999.0);
  const auto other_temperature = make("c.sqlite", 500.125, 100.0);

  const std::string sut = RunRecord::dump_cycle_tables(first);

  REQUIRE_THAT(sut, Contains("[building_change]") && Contains("500") && Contains("\"extinguish\""));
  REQUIRE(sut == RunRecord::dump_cycle_tables(same_but_timing_and_sender));
  REQUIRE(sut != RunRecord::dump_cycle_tables(other_temperature));
}

TEST_CASE("The sqlite3 shell reads the record while it is open and after it is closed", "[unit][kernel][record]") {
  const TempDir dir("record_shell");
  const auto file = dir / "run.sqlite";
  constexpr int kCycles = 4;
  RunRecord sut = RunRecord::create(file);

  record_cycles(sut, kCycles);

  REQUIRE(shell_query(file, "select count(*) from cycle") == std::to_string(kCycles) + "\n");
  sut.begin_cycle(kCycles + 1);
  sut.add_cycle(cycle_row(kCycles + 1));
  sut.commit_cycle();
  REQUIRE(shell_query(file, "select count(*) from cycle") == std::to_string(kCycles + 1) + "\n");
  sut.close();
  REQUIRE(shell_query(file, "select reason from command where accepted = 0 limit 1") == kRejected.reason + "\n");
}

}  // namespace
