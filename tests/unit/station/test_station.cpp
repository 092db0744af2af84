// The station's cycle (fais/station/station.hpp) on the street of street_map.hpp, brigades 500
// at road 100 and 501 at road 104, the station 900:
//
//   200 201 202 203 204
//   100-101-102-103-104
//   500             501
#include <catch2/catch.hpp>

#include "fais/station/station.hpp"

#include <filesystem>
#include <memory>
#include "street_map.hpp"

namespace {

using fais::EntityId;
using fais::agent::Activity;
using fais::agent::AgentReport;
using fais::agent::FireReport;
using fais::agent::Mission;
using fais::agent::Record;
using fais::agent::RoadReport;
using fais::agent::RoadState;
using fais::agent::Sense;
using fais::station::Station;
using fais::station::StationConfig;

using fais_test::street::kStation;
using fais_test::street::street_with_brigades;

/// A cycle's sense for the station: what the brigades said (`more`, then each one's state).
Sense station_hears(int cycle, const std::vector<Record>& more, const std::vector<AgentReport>& states) {
  Sense s;
  s.cycle = cycle;
  s.self.id = kStation;
  s.self.kind = fais::AgentKind::kFireStation;
  s.self.position = 202;
  std::vector<Record> said = more;
  said.insert(said.end(), states.begin(), states.end());
  s.heard.push_back({500, 1, fais::agent::encode(said)});
  return s;
}

/// The same, both brigades idle where the scenario put them, tanks full.
Sense station_hears(int cycle, const std::vector<Record>& more) {
  return station_hears(cycle, more, {AgentReport{500, 100, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, cycle},
                                     AgentReport{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, cycle}});
}

std::map<EntityId, EntityId> targets(const std::vector<Mission>& missions) {
  std::map<EntityId, EntityId> out;
  for (const Mission& m : missions) out[m.brigade] = m.target;
  return out;
}

StationConfig config(int critical_cycles, int mission_cycles) {
  StationConfig c;
  c.critical_cycles = critical_cycles;
  c.mission_cycles = mission_cycles;
  c.need_area_m2 = 1000;  // every street building needs one brigade
  return c;
}

}  // namespace

TEST_CASE("agent domains: a building behind a road the station knows closed is offered only to brigades that can reach it",
          "[station][domain]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(0, 10);
  c.need_area_m2 = 50;  // 100 m^2: 203 needs two brigades
  SECTION("all roads open: both brigades go to 203") {
    Station station(world, graph, kStation, c);
    const auto missions = station.think(station_hears(5, {FireReport{203, 1, 200, 5}}));
    CHECK(targets(missions) == std::map<EntityId, EntityId>{{500, 203}, {501, 203}});
  }
  SECTION("road 102 closed: 500, at 100, cannot reach 203's door on 103; only 501 goes") {
    Station station(world, graph, kStation, c);
    const auto missions = station.think(station_hears(5, {FireReport{203, 1, 200, 5}, RoadReport{102, RoadState::kClosed, 5}}));
    CHECK(targets(missions) == std::map<EntityId, EntityId>{{501, 203}});
    CHECK(station.last_cycle().candidates == 1);
  }
}

TEST_CASE("mission time-out frees the brigade: the station counts it free after the mission's last cycle and sends it again",
          "[station][mission]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  Station station(world, graph, kStation, config(0, 10));
  const std::vector<Record> fires = {FireReport{201, 1, 200, 5}, FireReport{203, 1, 200, 5}};
  auto missions = station.think(station_hears(5, fires));
  // Each to its nearer fire (500: 20 m to 201, 501: 20 m to 203), until cycle 15.
  REQUIRE(targets(missions) == std::map<EntityId, EntityId>{{500, 201}, {501, 203}});
  CHECK(missions.front().until_cycle == 15);
  for (int cycle = 6; cycle <= 15; ++cycle) {
    CHECK(station.think(station_hears(cycle, {})).empty());
    CHECK(station.free_brigades().empty());
  }
  missions = station.think(station_hears(16, {}));
  CHECK(station.missions().size() == 2);  // free at 16, and sent again at once: the fires still burn
  CHECK(targets(missions) == std::map<EntityId, EntityId>{{500, 201}, {501, 203}});
  CHECK(missions.front().until_cycle == 26);

}

TEST_CASE("mission re-say (a switch, off by default): a mission in force is said again to a brigade heard working on something else",
          "[station][mission]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(0, 10);
  c.resay = GENERATE(false, true);
  INFO("resay " << c.resay);
  Station station(world, graph, kStation, c);
  const std::vector<Record> fires = {FireReport{201, 1, 200, 5}, FireReport{203, 1, 200, 5}};
  REQUIRE(targets(station.think(station_hears(5, fires))) == std::map<EntityId, EntityId>{{500, 201}, {501, 203}});
  // Cycle 6: 500 says it goes to 201; 501, heard, goes nowhere: the radio lost its mission.
  const AgentReport obeys{500, 101, 15000, 10000, 0, Activity::kMoving, 201, 6};
  const AgentReport lost{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, 6};
  auto missions = station.think(station_hears(6, {}, {obeys, lost}));
  if (!c.resay) {
    CHECK(missions.empty());
    return;
  }
  REQUIRE(targets(missions) == std::map<EntityId, EntityId>{{501, 203}});
  CHECK(missions.front().until_cycle == 15);  // the same mission, not a new one
  CHECK(station.last_cycle().resaid == 1);
  CHECK(station.last_cycle().missions == 0);  // no new mission among them
  SECTION("over the radio budget it is not said, yet stays in force, and is said at the next chance") {
    station.unsent(missions);
    CHECK(station.missions().count(501) == 1);
    const AgentReport still{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, 7};
    CHECK(targets(station.think(station_hears(7, {}, {obeys, still}))) == std::map<EntityId, EntityId>{{501, 203}});
  }
  SECTION("said again, it waits for a report made after that: the next cycle's is older") {
    const AgentReport before{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, 6};
    CHECK(station.think(station_hears(7, {}, {obeys, before})).empty());
    // Still lost (reports of 7 and 8 name nothing): said once more, then never again.
    const AgentReport lost7{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, 7};
    CHECK(targets(station.think(station_hears(8, {}, {obeys, lost7}))) == std::map<EntityId, EntityId>{{501, 203}});
    for (int cycle = 9; cycle <= 12; ++cycle) {
      const AgentReport lost_again{501, 104, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, cycle - 1};
      CHECK(station.think(station_hears(cycle, {}, {obeys, lost_again})).empty());
    }
  }
  SECTION("refilling, it is away on purpose: not said again") {
    const AgentReport refilling{501, 104, 0, 10000, 0, Activity::kRefilling, fais::kNoEntity, 7};
    CHECK(station.think(station_hears(7, {}, {obeys, refilling})).empty());
  }
}

TEST_CASE("mission re-say: a brigade not heard since its mission was said is not said it again", "[station][mission]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(0, 10);
  c.resay = true;
  Station station(world, graph, kStation, c);
  const std::vector<Record> fires = {FireReport{201, 1, 200, 5}, FireReport{203, 1, 200, 5}};
  REQUIRE(targets(station.think(station_hears(5, fires))) == std::map<EntityId, EntityId>{{500, 201}, {501, 203}});
  // Both last heard at cycle 5, the cycle the missions were said: nothing tells they were lost.
  for (int cycle = 6; cycle <= 8; ++cycle) {
    const auto missions = station.think(station_hears(cycle, {}, {}));
    CHECK(missions.empty());
  }
}

TEST_CASE("the critical section sends every free brigade to the best building, then the assignment spreads them", "[station][critical]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  Station station(world, graph, kStation, config(3, 2));
  const std::vector<Record> fires = {FireReport{201, 1, 200, 5}, FireReport{203, 1, 200, 5}};
  // 201 and 203 are worth the same (3 unburnt neighbours each, HV 150 m, 60 m from the two
  // brigades in all): the lower id is the best. Both brigades go there, beyond its need of one.
  auto missions = station.think(station_hears(5, fires));
  CHECK(station.last_cycle().critical);
  CHECK(targets(missions) == std::map<EntityId, EntityId>{{500, 201}, {501, 201}});
  CHECK(station.think(station_hears(6, {})).empty());  // busy until 7
  CHECK(station.think(station_hears(7, {})).empty());
  // Cycle 8 is past the critical section (5, 6, 7): one each, the nearer.
  missions = station.think(station_hears(8, {}));
  CHECK_FALSE(station.last_cycle().critical);
  CHECK(targets(missions) == std::map<EntityId, EntityId>{{500, 201}, {501, 203}});
  CHECK((station.last_cycle().assignment.status == "solved" || station.last_cycle().assignment.status == "acceptable"));
}

TEST_CASE("B2 Sample-Station: each reported fire, by id, to the nearest free brigade, one brigade per building", "[station][b2]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(3, 10);
  c.team = fais::teams::StationPolicy::kSampleStation;
  Station station(world, graph, kStation, c);
  // 202 is reported first by id but both are 30 m from it: the lower id, 500, takes it; 203 then
  // goes to 501, the only one left; 204 finds nobody free.
  const auto missions = station.think(station_hears(5, {FireReport{202, 1, 200, 5}, FireReport{203, 1, 200, 5}, FireReport{204, 1, 200, 5}}));
  CHECK(targets(missions) == std::map<EntityId, EntityId>{{500, 202}, {501, 203}});
  CHECK_FALSE(station.last_cycle().critical);
}

TEST_CASE("traffic control: a brigade stuck on its way near its target is told to stand in a building beside it", "[station][traffic]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(0, 10);
  c.extinguish_range_mm = 20'000;  // from road 101 (31.6 m from 204) it cannot reach 204
  auto hears = [](int cycle, const std::vector<Record>& more) {
    // 500 is on its way (moving) but stays on 101; 501 has no water: not free.
    return station_hears(cycle, more, {AgentReport{500, 101, 15000, 10000, 0, Activity::kMoving, 204, cycle},
                                       AgentReport{501, 104, 0, 10000, 0, Activity::kRefilling, fais::kNoEntity, cycle}});
  };
  for (const bool traffic : {true, false}) {
    c.traffic = traffic;
    Station station(world, graph, kStation, c);
    REQUIRE(targets(station.think(hears(5, {FireReport{204, 1, 200, 5}}))) == std::map<EntityId, EntityId>{{500, 204}});
    CHECK(station.think(hears(6, {})).empty());
    CHECK(station.think(hears(7, {})).empty());
    const auto advice = station.think(hears(8, {}));  // on 101 since cycle 5: three cycles
    if (!traffic) {
      CHECK(advice.empty());
      continue;
    }
    // Beside 204 within 20 m: 203 (10 m) and 202 (20 m); 500 reaches 202 in 20 m, 203 in 30 m.
    REQUIRE(advice.size() == 1);
    CHECK(advice[0].brigade == 500);
    CHECK(advice[0].target == 204);
    CHECK(advice[0].stand == 202);
    CHECK(advice[0].until_cycle == 15);  // the mission's time is unchanged
    CHECK(station.last_cycle().advised == 1);
    CHECK(station.think(hears(9, {})).empty());  // advised once
  }
}

TEST_CASE("traffic control: a stand is any building in extinguishing range of the target, not only its valuation neighbours", "[station][traffic]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(0, 10);
  c.extinguish_range_mm = 20'000;
  c.value.neighbour_radius_m = 5;  // 204's neighbours for V(b): 203 alone (a shared wall)
  auto hears = [](int cycle, const std::vector<Record>& more) {
    return station_hears(cycle, more, {AgentReport{500, 101, 15000, 10000, 0, Activity::kMoving, 204, cycle}});
  };
  Station station(world, graph, kStation, c);
  station.think(hears(5, {FireReport{204, 1, 200, 5}}));
  station.think(hears(6, {}));
  station.think(hears(7, {}));
  const auto advice = station.think(hears(8, {}));
  // 202 lies 20 m from 204, within range though 10 m beyond the neighbour radius, and 500 on 101
  // reaches it in 20 m (203: 30 m).
  REQUIRE(advice.size() == 1);
  CHECK(advice[0].stand == 202);
}

TEST_CASE("traffic control: a free brigade jammed near the fire it chose is advised too, on fresh reports of it trying to move only",
          "[station][traffic]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  StationConfig c = config(0, 10);
  c.extinguish_range_mm = 20'000;
  c.need_counts_missions = true;
  // 501 (on 104, beside 204) holds 204's one place; 500 heads for 204 on its own and stays on 101.
  const AgentReport east{501, 104, 15000, 10000, 0, Activity::kExtinguishing, 204, 0};
  auto report = [](EntityId at, Activity activity, int cycle) { return AgentReport{500, at, 15000, 10000, 0, activity, 204, cycle}; };
  auto with_cycle = [](AgentReport r, int cycle) {
    r.cycle = cycle;
    return r;
  };

  SECTION("stuck for three reports: a mission to stand in a building beside 204, for a mission's time") {
    Station station(world, graph, kStation, c);
    REQUIRE(targets(station.think(station_hears(5, {FireReport{204, 1, 200, 5}}, {with_cycle(east, 5), report(101, Activity::kMoving, 5)}))) ==
            std::map<EntityId, EntityId>{{501, 204}});
    for (int cycle = 6; cycle <= 7; ++cycle) {
      CHECK(station.think(station_hears(cycle, {}, {with_cycle(east, cycle), report(101, Activity::kMoving, cycle)})).empty());
    }
    const auto advice = station.think(station_hears(8, {}, {with_cycle(east, 8), report(101, Activity::kMoving, 8)}));
    REQUIRE(advice.size() == 1);
    CHECK(advice[0] == Mission{500, 204, 202, 18});
  }
  SECTION("one report, never heard again: no evidence of a jam") {
    Station station(world, graph, kStation, c);
    station.think(station_hears(5, {FireReport{204, 1, 200, 5}}, {with_cycle(east, 5), report(101, Activity::kMoving, 5)}));
    for (int cycle = 6; cycle <= 10; ++cycle) {
      station.think(station_hears(cycle, {}, {with_cycle(east, cycle)}));
      CHECK(station.last_cycle().advised == 0);
    }
  }
  SECTION("spraying where it stands is no jam") {
    Station station(world, graph, kStation, c);
    station.think(station_hears(5, {FireReport{204, 1, 200, 5}}, {with_cycle(east, 5), report(101, Activity::kExtinguishing, 5)}));
    for (int cycle = 6; cycle <= 10; ++cycle) {
      station.think(station_hears(cycle, {}, {with_cycle(east, cycle), report(101, Activity::kExtinguishing, cycle)}));
      CHECK(station.last_cycle().advised == 0);
    }
  }
}

TEST_CASE("a station that joins late (restarted) skips the critical section", "[station][critical]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  Station station(world, graph, kStation, config(3, 2));
  const auto missions = station.think(station_hears(50, {FireReport{201, 1, 200, 50}, FireReport{203, 1, 200, 50}}));
  CHECK_FALSE(station.last_cycle().critical);
  CHECK(targets(missions) == std::map<EntityId, EntityId>{{500, 201}, {501, 203}});
}

TEST_CASE("infernos last (a switch, off by default): the station offers a fieryness-3 building only after every younger fire",
          "[station][inferno]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  for (const bool last : {false, true}) {
    INFO("infernos last " << last);
    StationConfig c = config(0, 10);
    c.infernos_last = last;
    c.candidates = 1;  // only the first candidate is offered
    Station station(world, graph, kStation, c);
    // 201 an inferno 20 m from brigade 500, 203 a young fire 40 m away.
    const auto missions = station.think(station_hears(5, {FireReport{201, 3, 900, 5}, FireReport{203, 1, 200, 5}}));
    REQUIRE_FALSE(missions.empty());
    CHECK(missions.front().target == (last ? 203 : 201));
  }
}

TEST_CASE("prediction: the shipped networks load and feed each cycle, a missing folder is refused at start by name", "[station][prediction]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  auto predictor = std::make_shared<const fais::predict::Predictor>(
      fais::predict::Predictor::load(std::filesystem::path(FAIS_SOURCE_DIR) / "predict/networks"));
  Station station(world, graph, kStation, config(0, 10));
  station.think(station_hears(5, {FireReport{202, 2, 300, 5}}));
  CHECK(station.last_cycle().predicted_ignitions == -1);  // no predictor yet
  station.set_predictor(predictor);
  const auto missions = station.think(station_hears(6, {FireReport{202, 2, 320, 6}}));
  // The count is the networks' own answer for 202's unburnt neighbours, from what the station
  // knows: 202 reported once since the predictor came (fieryness 2, 320 C at cycle 6).
  const fais::predict::Layout layout(world.map, {});
  fais::predict::Knowledge known(world.map.buildings.size());
  const int fire = static_cast<int>(world.map.building(202) - world.map.buildings.data());
  known[static_cast<std::size_t>(fire)] = fais::predict::Seen{}.then(6, 2, 320);
  int expected = 0;
  for (const auto& n : layout.near(fire)) {
    if (predictor->forecast(fais::predict::features(layout, known, n.building, 6)).likely[1]) ++expected;
  }
  REQUIRE_FALSE(layout.near(fire).empty());
  CHECK(station.last_cycle().predicted_ignitions == expected);
  CHECK_FALSE(missions.empty());
  CHECK_THROWS_WITH(fais::predict::Predictor::load("/nowhere/networks"), Catch::Contains("/nowhere/networks/ignition.net: no such network file"));
}

TEST_CASE("station.cfg, the file ./fais run gives the station, says the built-in defaults of its switches", "[station]") {
  // A default changed in one place only would make `fais run` and a test's Station disagree.
  const auto file = fais::Config::load(std::filesystem::path(FAIS_SOURCE_DIR) / "station/station.cfg");
  const StationConfig listed = StationConfig::from(fais::Config{}, file);
  const StationConfig built_in;
  CHECK(listed.prediction == built_in.prediction);
  CHECK_FALSE(built_in.prediction);  // off since issue 27 (README, "Prediction")
  CHECK(listed.traffic == built_in.traffic);
  CHECK(listed.infernos_last == built_in.infernos_last);
  CHECK(listed.candidates == built_in.candidates);
  CHECK(listed.mission_cycles == built_in.mission_cycles);
  CHECK(listed.critical_cycles == built_in.critical_cycles);
  CHECK(listed.resay == built_in.resay);
}
