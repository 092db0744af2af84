// A FAIS brigade's own choices on the street of ../station/street_map.hpp (fais_policy.hpp),
// brigades 500 at road 100 and 501 at road 104:
//
//   200 201 202 203 204
//   100-101-102-103-104
//   500             501
#include <catch2/catch.hpp>

#include "../station/street_map.hpp"
#include "fais/brigade/brigade.hpp"

namespace {

using fais::EntityId;
using fais::agent::Activity;
using fais::agent::AgentReport;
using fais::agent::FireReport;
using fais::agent::Mission;
using fais::agent::Record;
using fais::agent::Sense;

using fais_test::street::kStation;
using fais_test::street::street_with_brigades;

// Brigade 500's sense at road 100 with a full tank, hearing `said` from `sender` (nothing if empty).
Sense sense_at_100(const fais::World& world, int cycle, EntityId sender, const std::vector<Record>& said) {
  Sense s;
  s.cycle = cycle;
  s.self.id = 500;
  s.self.position = 100;
  s.self.location = world.map.area(100)->centroid;
  s.self.water_l = 15000;
  if (!said.empty()) s.heard.push_back({sender, 1, fais::agent::encode(said)});
  return s;
}

}  // namespace

TEST_CASE("without a station each brigade runs the station's assignment on what it knows, and brigades that know the same agree",
          "[brigade][stationless]") {
  fais::World world = street_with_brigades();
  world.scenario.agents.erase(world.scenario.agents.begin());  // no fire station in this scenario
  const fais::RoadGraph graph(world.map);
  fais::brigade::BrigadeConfig bc;
  bc.extinguish_range_mm = 5'000;  // from a road it reaches only the building above it
  bc.local_missions.critical_cycles = 0;
  fais::brigade::Brigade west(world, graph, 500, bc);
  fais::brigade::Brigade east(world, graph, 501, bc);
  // Both hear the same: the two fires, and each other's state.
  const std::vector<Record> said = {FireReport{201, 1, 200, 3}, FireReport{203, 1, 200, 3},
                                    AgentReport{500, 100, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, 3},
                                    AgentReport{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, 3}};
  auto sense = [&](EntityId me, EntityId at) {
    Sense s;
    s.cycle = 3;
    s.self.id = me;
    s.self.position = at;
    s.self.location = world.map.area(at)->centroid;
    s.self.water_l = 15000;
    s.heard.push_back({me == 500 ? 501 : 500, 1, fais::agent::encode(said)});
    return s;
  };
  const auto w = west.think(sense(500, 100));
  const auto e = east.think(sense(501, 104));
  CHECK(west.station_absent());
  CHECK(w.plan == fais::brigade::Plan::kMission);
  CHECK(e.plan == fais::brigade::Plan::kMission);
  // The assignment each ran: 500 -> 201, 501 -> 203 (20 m each); each knows the other's mission.
  REQUIRE(west.mission().has_value());
  REQUIRE(east.mission().has_value());
  CHECK(west.mission()->target == 201);
  CHECK(east.mission()->target == 203);
  CHECK(w.target == 201);
  CHECK(e.target == 203);
}

TEST_CASE("infernos last (a switch, on by default): its own choice takes a fieryness-3 building only after every younger fire",
          "[brigade][inferno]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  for (const bool last : {false, true}) {
    INFO("infernos last " << last);
    fais::brigade::BrigadeConfig bc;
    bc.extinguish_range_mm = 5'000;
    bc.local_assignment = false;
    bc.infernos_last = last;
    fais::brigade::Brigade brigade(world, graph, 500, bc);
    Sense s;
    s.cycle = 5;
    s.self.id = 500;
    s.self.position = 100;
    s.self.location = world.map.area(100)->centroid;
    s.self.water_l = 15000;
    // 201 an inferno 20 m away, 203 a young fire 40 m away.
    s.heard.push_back({501, 1, fais::agent::encode(std::vector<Record>{FireReport{201, 3, 900, 5}, FireReport{203, 1, 200, 5}})});
    CHECK(brigade.think(s).target == (last ? 203 : 201));
  }
  CHECK(fais::brigade::BrigadeConfig{}.infernos_last);
}

TEST_CASE("mission time-out: the brigade obeys the station's mission up to its last cycle, then chooses for itself",
          "[brigade][mission]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  fais::brigade::BrigadeConfig bc;
  bc.extinguish_range_mm = 15'000;
  bc.local_assignment = false;  // the station is silent after cycle 5: here it stays in charge
  fais::brigade::Brigade brigade(world, graph, 500, bc);
  auto brigade_sense = [&](int cycle, const std::vector<Record>& heard) { return sense_at_100(world, cycle, kStation, heard); };
  // The station sends it to 203 (not its nearest) until cycle 15; it knows both fires.
  auto d = brigade.think(brigade_sense(5, {FireReport{201, 1, 200, 5}, FireReport{203, 1, 200, 5}, Mission{500, 203, fais::kNoEntity, 15}}));
  CHECK(d.plan == fais::brigade::Plan::kMission);
  CHECK(d.target == 203);
  CHECK(brigade.think(brigade_sense(15, {})).plan == fais::brigade::Plan::kMission);
  d = brigade.think(brigade_sense(16, {}));
  CHECK(d.plan == fais::brigade::Plan::kOwnFire);
  CHECK(d.target == 201);  // its own choice: the nearest
}

TEST_CASE("local-yield (a switch, off): a mission from its own planner gives way to a fire in range",
          "[brigade][stationless]") {
  fais::World world = street_with_brigades();
  world.scenario.agents.erase(world.scenario.agents.begin());  // no fire station in this scenario
  const fais::RoadGraph graph(world.map);
  for (const bool yield : {false, true}) {
    INFO("local-yield " << yield);
    fais::brigade::BrigadeConfig bc;
    bc.extinguish_range_mm = 5'000;  // from a road it reaches only the building above it
    bc.local_assignment = true;
    bc.local_yield = yield;
    bc.local_missions.critical_cycles = 0;
    fais::brigade::Brigade west(world, graph, 500, bc);
    auto sense = [&](int cycle, const std::vector<Record>& said) { return sense_at_100(world, cycle, 501, said); };
    // Cycle 3: one fire, 203, and 501 refilling: its own planner sends 500 there, for ten cycles.
    const auto first = west.think(sense(3, {FireReport{203, 1, 200, 3}, AgentReport{501, 104, 0, 10000, 0, Activity::kRefilling, fais::kNoEntity, 3}}));
    REQUIRE(west.mission().has_value());
    CHECK(west.mission()->target == 203);
    CHECK(first.plan == fais::brigade::Plan::kMission);
    // Cycle 4: a new fire in range, 200, above the road it stands on.
    const auto next = west.think(sense(4, {FireReport{200, 1, 200, 4}, AgentReport{501, 104, 0, 10000, 0, Activity::kRefilling, fais::kNoEntity, 4}}));
    CHECK(next.target == (yield ? 200 : 203));
  }
}
