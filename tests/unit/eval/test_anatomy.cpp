// fais::eval::anatomy_of: the anatomy of a run from a record written by hand, each figure worked
// out from the rows below.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "fais/core/error.hpp"
#include "fais/eval/anatomy.hpp"
#include "fais/eval/tournament.hpp"
#include "fais/kernel/run_record.hpp"

namespace {

namespace fs = std::filesystem;
using fais::kernel::AgentStateRow;
using fais::kernel::BuildingChangeRow;
using fais::kernel::CommandRow;
using fais::kernel::IgnitionRow;
using fais::kernel::MessageRow;
using fais::kernel::RunRecord;

constexpr fais::EntityId kBrigade = 900, kStation = 700;

CommandRow water(fais::EntityId target, int litres, bool accepted = true) {
  return {kBrigade, "firesim", "extinguish_check", "target " + std::to_string(target) + " water " + std::to_string(litres),
          accepted, accepted ? "" : "out of range"};
}

AgentStateRow brigade(const std::string& status, int water_l) { return {kBrigade, 5, 0, 0, 10000, 0, water_l, status}; }

/// Buildings 1 (scenario fire at cycle 0), 2 (spreads at cycle 2), 3 (random at cycle 3, never
/// watered); brigade 900 sprays 1 at cycle 2 (heating) and 4 (inferno; it burns out), 2 at cycle 5;
/// the station 700 sits in itself and is not a brigade.
fs::path write_record(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fais-anatomy-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunRecord r = RunRecord::create(dir / "run.sqlite");
  for (int c = 1; c <= 6; ++c) {
    r.begin_cycle(c);
    fais::kernel::CycleRow row;
    row.cycle = c;
    r.add_cycle(row);
    switch (c) {
      case 1:
        r.add_ignition(0, IgnitionRow{1, "scenario", -1});
        r.add_building_change(BuildingChangeRow{1, 1, 60});
        r.add_agent_state(brigade("moving", 15000));
        break;
      case 2:
        r.add_ignition(2, IgnitionRow{2, "spread", -1});
        r.add_building_change(BuildingChangeRow{2, 1, 50});
        r.add_command(water(1, 1000));
        r.add_command(water(2, 500, false));  // rejected: no water landed
        r.add_agent_state(brigade("extinguishing", 14000));
        break;
      case 3:
        r.add_ignition(3, IgnitionRow{3, "random", -1});
        r.add_building_change(BuildingChangeRow{1, 3, 400});
        r.add_building_change(BuildingChangeRow{3, 1, 70});
        r.add_agent_state(brigade("stopped", 14000));
        break;
      case 4:
        r.add_command(water(1, 2000));
        r.add_building_change(BuildingChangeRow{1, 8, 20});
        r.add_agent_state(brigade("extinguishing", 12000));
        break;
      case 5:
        r.add_command(water(2, 1500));
        r.add_agent_state(brigade("extinguishing", 10500));
        r.add_message(MessageRow{kBrigade, 1, 40, "delivered", 2, 2, 0});
        r.add_message(MessageRow{kBrigade, 1, 40, "over_bandwidth", 2, 0, 0});
        break;
      case 6:
        r.add_agent_state(brigade("idle", 12000));  // the tank grew: refilling
        break;
    }
    r.add_agent_state(AgentStateRow{kStation, kStation, 0, 0, 10000, 0, 0, "idle"});
    r.commit_cycle();
  }
  r.close();
  return dir;
}

}  // namespace

TEST_CASE("The anatomy of a run counts fires, time to water, where water went and what brigades did",
          "[unit][eval][anatomy]") {
  const fs::path dir = write_record("figures");

  const fais::eval::RunAnatomy sut = fais::eval::anatomy_of(dir / "run.sqlite");

  CHECK(sut.cycles == 6);
  CHECK(sut.ignitions == std::map<std::string, int>{{"random", 1}, {"scenario", 1}, {"spread", 1}});
  CHECK(sut.buildings_ignited == 3);
  // 1: fire 0, water 2 (2 cycles); 2: fire 2, water 5 (3 cycles); 3 never.
  REQUIRE(sut.median_cycles_to_water.has_value());
  CHECK(*sut.median_cycles_to_water == 2.5);
  CHECK(sut.never_sprayed == 1);
  CHECK(sut.water_l == 4500);
  // Cycle 2 on 1 at fieryness 1 (cycle 1's), cycle 4 on 1 at 3 (cycle 3's), cycle 5 on 2 at 1.
  CHECK(sut.water_by_fieryness[1] == 2500);
  CHECK(sut.water_by_fieryness[3] == 2000);
  CHECK(sut.water_on_burnt_out_l == 3000);  // building 1 ends at 8
  CHECK(sut.brigade_cycles ==
        std::map<std::string, std::int64_t>{{"extinguishing", 3}, {"moving", 1}, {"refilling", 1}, {"stopped", 1}});
  CHECK(sut.messages == std::map<std::string, std::int64_t>{{"delivered", 1}, {"over_bandwidth", 1}});

  const std::string text = fais::eval::anatomy_text(sut);
  CHECK_THAT(text, Catch::Contains("caught fire: 3 buildings; random 1 scenario 1 spread 1"));
  CHECK_THAT(text, Catch::Contains("first water: after a median 2.5 cycles; 1 buildings caught fire and never got water"));
  CHECK_THAT(text, Catch::Contains("on buildings that burnt out anyway: 3000 l"));
  fs::remove_all(dir);
}

TEST_CASE("The tournament page says why, from each run's anatomy", "[unit][eval][anatomy]") {
  const fs::path dir = write_record("page");
  std::ofstream(dir / "summary.json") << R"({"status": "complete", "building_damage_score": 0.7, "burnt_ratio": 0.25})";
  const fais::eval::RunOutcome o = fais::eval::read_outcome(dir, "b0", "sakae", 1);
  REQUIRE(o.anatomy.has_value());

  const std::string md = fais::eval::results_markdown({o}, {"sakae"}, fais::eval::parse_teams("b0"), {1}, "./fais eval ...");

  // 3 fires, 2.5 cycles, 1 never; water 2500 / 0 / 2000 / 0 of 4500; 3000 of 4500 on burnt out;
  // 6 brigade-cycles: 1 moving, 1 stopped, 3 spraying, 1 refilling, 0 idle.
  CHECK_THAT(md, Catch::Contains("| b0 | 3.0 | 2.5 | 1.0 | 56% / 0% / 44% / 0% | 67% | 17% / 17% / 50% / 17% / 0% | - |"));
  fs::remove_all(dir);
}

TEST_CASE("What the station knew is its report's fires against the record's fires burning", "[unit][eval][anatomy]") {
  const fs::path dir = fs::temp_directory_path() / ("fais-anatomy-knew-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    RunRecord r = RunRecord::create(dir / "run.sqlite");
    for (int c = 1; c <= 3; ++c) {
      r.begin_cycle(c);
      fais::kernel::CycleRow row;
      row.cycle = c;
      row.buildings_on_fire = c == 1 ? 0 : 4;  // no fire after cycle 1; 4 after cycles 2 and 3
      r.add_cycle(row);
      r.commit_cycle();
    }
  }
  fais::eval::RunAnatomy sut = fais::eval::anatomy_of(dir / "run.sqlite");
  fais::eval::add_station_knowledge(sut, dir);
  CHECK_FALSE(sut.station_knew_share.has_value());  // no station report: nothing claimed

  // Cycle 3's sense knew 1 of cycle 2's 4; cycle 4's would carry cycle 3's, and there is none: 0.
  std::ofstream(dir / "agent_700.json") << R"({"agent": 700, "fires_known_by_cycle": [0, 0, 0, 1]})";
  std::ofstream(dir / "agent_900.json") << R"({"agent": 900})";
  fais::eval::add_station_knowledge(sut, dir);
  REQUIRE(sut.station_knew_share.has_value());
  CHECK(*sut.station_knew_share == Approx((0.25 + 0.0) / 2));
  CHECK_THAT(fais::eval::anatomy_text(sut), Catch::Contains("the station knew: 12% of the buildings on fire"));
  fs::remove_all(dir);
}

TEST_CASE("An extinguish verdict the anatomy cannot read is named with its cycle", "[unit][eval][anatomy]") {
  const fs::path dir = fs::temp_directory_path() / ("fais-anatomy-bad-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    RunRecord r = RunRecord::create(dir / "run.sqlite");
    r.begin_cycle(1);
    r.add_command(CommandRow{kBrigade, "firesim", "extinguish_check", "target x", true, ""});
    r.commit_cycle();
  }
  CHECK_THROWS_WITH(fais::eval::anatomy_of(dir / "run.sqlite"),
                    Catch::Contains("run.sqlite: cycle 1: extinguish_check 'target x' is not 'target T water W'"));
  fs::remove_all(dir);
}
