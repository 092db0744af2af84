// The FAIS brigade's layers together (fais/brigade/brigade.hpp) on the hand-built grid of
// grid_map.hpp, with building 200 (door to 102) the refuge and road 108 a hydrant:
//
//   106 107 108(H)
//   103 104 105  200 (refuge)
//   100 101 102
//
// Extinguish range 20 m: from 102 or 105 (15.8 m to 200's centre) it can spray 200, from 101
// (25.5 m) it cannot.
#include <catch2/catch.hpp>

#include "grid_sense.hpp"
#include "fais/brigade/brigade.hpp"

namespace {

using namespace fais::brigade;
using fais::EntityId;
using fais::agent::FireReport;
using fais::agent::Mission;
using fais::agent::Sense;
using Action = Decision::Action;

constexpr EntityId kMe = 500;
constexpr EntityId kStation = 900;

fais::World grid_world() { return fais_test::grid::grid_world(kMe, kStation); }

BrigadeConfig config() {
  BrigadeConfig c;
  c.extinguish_range_mm = 20'000;
  c.collision = {2, 10};  // the cases below count two strikes and ten cycles
  return c;
}

/// The hose reaching farther than sight: from 101 (25.5 m from 200's centre) it may spray 200,
/// but it sees 200 only from 102 or 105 (15.8 m).
BrigadeConfig reach_beyond_sight() {
  BrigadeConfig c = config();
  c.extinguish_range_mm = 30'000;
  c.sight_range_mm = 20'000;
  return c;
}

struct Fixture {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  Brigade brigade{world, graph, kMe, config()};

  Sense at(int cycle, EntityId position, int water = 15000) const { return fais_test::grid::sense_at(world, kMe, cycle, position, water); }
};

fais::agent::HeardMessage from_station(const std::vector<fais::agent::Record>& records) {
  return {kStation, 1, fais::agent::encode(records)};
}

}  // namespace

TEST_CASE("with no fire known the brigade wanders to what it has no news of", "[brigade][decision]") {
  Fixture f;
  const Decision d = f.brigade.think(f.at(1, 100));
  CHECK(d.plan == Plan::kWander);
  CHECK(d.action == Action::kMove);
  CHECK(d.path == std::vector<EntityId>{100, 101, 102, 200});
}

TEST_CASE("it goes to the nearest fire it knows, up to its door, and sprays the most it may once in range", "[brigade][decision]") {
  Fixture f;
  Sense s = f.at(4, 100);
  s.buildings.push_back({200, 1, 250});
  Decision d = f.brigade.think(s);
  CHECK(d.plan == Plan::kOwnFire);
  CHECK(d.action == Action::kMove);
  CHECK(d.path == std::vector<EntityId>{100, 101, 102});  // to the nearest road in range, not into it
  CHECK(d.target == 200);

  d = f.brigade.think(f.at(5, 102, 700));
  CHECK(d.action == Action::kExtinguish);
  CHECK(d.target == 200);
  CHECK(d.water_l == 700);  // all it has: less than the 1000 L a cycle allows
  d = f.brigade.think(f.at(6, 102));
  CHECK(d.water_l == 1000);
  // Its feedback: its state, working on 200.
  const auto said = f.brigade.feedback(d);
  const auto& me = std::get<fais::agent::AgentReport>(said.back());
  CHECK(me.activity == fais::agent::Activity::kExtinguishing);
  CHECK(me.target == 200);
}

TEST_CASE("a brigade out of range on a road that is in range from its centre walks to another stand", "[brigade][decision]") {
  Fixture f;
  Sense s = f.at(4, 102);
  s.self.location = {20'500, 500};  // the far corner of 102: 20.1 m from 200's centre
  s.buildings.push_back({200, 1, 250});
  const Decision d = f.brigade.think(s);
  CHECK(d.action == Action::kMove);
  CHECK(d.path == std::vector<EntityId>{102, 105});
}

TEST_CASE("a dry brigade goes to a refuge before a nearer hydrant", "[brigade][heuristic]") {
  Fixture f;
  const Decision d = f.brigade.think(f.at(4, 105, 100));
  CHECK(d.plan == Plan::kRefill);
  // The hydrant 108 is one hop from 105, the refuge 200 two (105, 102, 200).
  CHECK(d.path == std::vector<EntityId>{105, 102, 200});
}

TEST_CASE("a brigade resting on a hydrant whose tank does not rise counts it held by another and leaves", "[brigade][heuristic]") {
  // 5 000 L: a useful shot, but under the two thirds of a tank it waits for at a hydrant.
  Fixture f;
  BrigadeConfig c = config();
  c.hydrant_held_cycles = 20;
  Brigade held{f.world, f.graph, kMe, c};
  CHECK(held.think(f.at(4, 108, 5000)).plan == Plan::kRefill);
  CHECK(held.think(f.at(5, 108, 5000)).plan == Plan::kRefill);
  const Decision d = held.think(f.at(6, 108, 5000));  // a second cycle with no rise: held
  CHECK(d.plan == Plan::kWander);
  CHECK(d.action == Action::kMove);

  SECTION("a tank that rises keeps it there") {
    Brigade filling{f.world, f.graph, kMe, c};
    for (int cycle = 4; cycle <= 8; ++cycle) CHECK(filling.think(f.at(cycle, 108, 5000 + 400 * (cycle - 4))).plan == Plan::kRefill);
  }
  SECTION("with the switch at 0 it waits") {
    for (int cycle = 4; cycle <= 8; ++cycle) CHECK(f.brigade.think(f.at(cycle, 108, 5000)).plan == Plan::kRefill);
  }
  SECTION("dry, it refills elsewhere") {
    Brigade dry{f.world, f.graph, kMe, c};
    for (int cycle = 4; cycle <= 5; ++cycle) CHECK(dry.think(f.at(cycle, 108, 100)).action == Action::kRest);
    const Decision to_refuge = dry.think(f.at(6, 108, 100));
    CHECK(to_refuge.plan == Plan::kRefill);
    CHECK(to_refuge.path.back() == 200);
  }
}

TEST_CASE("critical injury and water insufficiency pre-empt the fire it was fighting", "[brigade][heuristic]") {
  Fixture f;
  Sense s = f.at(4, 101, 100);  // less than a useful shot (333 L)
  s.buildings.push_back({200, 2, 400});
  Decision d = f.brigade.think(s);
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.path == std::vector<EntityId>{101, 102, 200});  // the refuge (2 hops) before the hydrant (3)

  Sense hurt = f.at(5, 104, 15000);
  hurt.self.damage = 40;
  d = f.brigade.think(hurt);
  CHECK(d.plan == Plan::kRefuge);
  CHECK(d.path.back() == 200);

  // At the refuge with a half tank it stays until full.
  d = f.brigade.think(f.at(6, 200, 7000));
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.action == Action::kRest);
  CHECK_FALSE(d.no_path);
}

TEST_CASE("the station's mission is obeyed while it lasts, and dropped by the core layer once its target is out",
          "[brigade][decision][core]") {
  Fixture f;
  Sense s = f.at(3, 100);
  s.buildings.push_back({200, 1, 300});
  s.heard.push_back(from_station({Mission{kMe, 200, 105, 10}}));
  Decision d = f.brigade.think(s);
  CHECK(d.plan == Plan::kMission);
  CHECK(d.path.back() == 105);  // where the station said to stand

  d = f.brigade.think(f.at(4, 105));
  CHECK(d.plan == Plan::kMission);
  CHECK(d.action == Action::kExtinguish);

  Sense out = f.at(5, 105);
  out.buildings.push_back({200, 4, 90});  // put out (water damage)
  d = f.brigade.think(out);
  CHECK(d.rules == std::vector<std::string>{"target-out"});
  CHECK(d.plan == Plan::kWander);  // no other fire known
  CHECK(f.brigade.rule_counts().at("target-out") == 1);
}

TEST_CASE("a road seen closed is planned around, with every way closed the trapped rule fires and it says so",
          "[brigade][heuristic][core]") {
  Fixture f;
  Sense s = f.at(2, 100);
  s.buildings.push_back({200, 2, 400});
  s.blockades.push_back({7000, 101});
  Decision d = f.brigade.think(s);
  CHECK(d.path == std::vector<EntityId>{100, 103, 104, 105});  // around 101, to 105 within range

  Sense walled = f.at(3, 100);
  walled.blockades.push_back({7001, 103});
  d = f.brigade.think(walled);
  CHECK(d.no_path);
  CHECK(d.action == Action::kRest);
  CHECK(d.rules == std::vector<std::string>{"trapped"});
  CHECK(std::get<fais::agent::AgentReport>(f.brigade.feedback(d).back()).activity == fais::agent::Activity::kTrapped);
}

TEST_CASE("a brigade that fails to leave its area twice plans around that edge, and the trapped rule puts it back",
          "[brigade][heuristic][collision]") {
  Fixture f;
  Sense s = f.at(1, 100);
  s.buildings.push_back({200, 2, 400});
  Decision d = f.brigade.think(s);
  REQUIRE(d.path == std::vector<EntityId>{100, 101, 102});
  d = f.brigade.think(f.at(2, 100));  // stuck once
  CHECK(d.path == std::vector<EntityId>{100, 101, 102});
  d = f.brigade.think(f.at(3, 100));  // stuck twice: 100 -> 101 leaves the graph for 10 cycles
  CHECK(f.brigade.roads().is_blocked(100, 101, 3));
  CHECK(d.path == std::vector<EntityId>{100, 103, 104, 105});
  // Walled in on the other side too: the trapped rule puts the removed edge back, and it tries
  // that way again.
  Sense walled = f.at(4, 100);
  walled.blockades.push_back({7001, 103});
  d = f.brigade.think(walled);
  CHECK(d.rules == std::vector<std::string>{"trapped"});
  CHECK_FALSE(d.no_path);
  CHECK(d.path == std::vector<EntityId>{100, 101, 102});
  CHECK_FALSE(f.brigade.roads().is_blocked(100, 101, 4));
}

TEST_CASE("feedback at set intervals: news at once, its state every interval or when what it does changes", "[brigade][feedback]") {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  BrigadeConfig c = config();
  c.feedback_interval = 3;
  Brigade brigade{world, graph, kMe, c};
  auto sense = [&](int cycle) {
    Sense s = fais_test::grid::sense_at(world, kMe, cycle, 102, 15000);
    s.buildings.push_back({200, 1, 250});
    return s;
  };
  auto says_state = [](const std::vector<fais::agent::Record>& r) {
    return std::any_of(r.begin(), r.end(), [](const auto& x) { return std::holds_alternative<fais::agent::AgentReport>(x); });
  };
  std::vector<int> state_cycles;
  for (int cycle = 4; cycle <= 10; ++cycle) {
    const auto said = brigade.feedback(brigade.think(sense(cycle)));
    if (cycle == 4) CHECK(std::holds_alternative<FireReport>(said.front()));  // news: first seen burning
    if (says_state(said)) state_cycles.push_back(cycle);
  }
  // Cycle 4: extinguishing is new; then every third cycle.
  CHECK(state_cycles == std::vector<int>{4, 6, 9});
}

TEST_CASE("repeat-out (a switch, off): it says again a building it sees put out, unless another said it within 3 cycles",
          "[brigade][feedback]") {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  auto sense = [&](int cycle) {
    Sense s = fais_test::grid::sense_at(world, kMe, cycle, 102, 15000);
    s.buildings.push_back({200, 5, 30});  // put out, slightly burnt
    return s;
  };
  auto says_200 = [](const std::vector<fais::agent::Record>& r) {
    return std::any_of(r.begin(), r.end(), [](const auto& x) { return std::holds_alternative<FireReport>(x) && std::get<FireReport>(x).building == 200; });
  };
  for (const bool on : {false, true}) {
    INFO("repeat-out " << on);
    BrigadeConfig c = config();
    c.repeat_out = on;
    Brigade brigade{world, graph, kMe, c};
    CHECK(says_200(brigade.feedback(brigade.think(sense(4)))));  // news: said either way
    CHECK(says_200(brigade.feedback(brigade.think(sense(5)))) == on);
    Sense heard = sense(6);
    heard.heard.push_back({501, 1, fais::agent::encode(std::vector<fais::agent::Record>{FireReport{200, 5, 30, 5}})});
    CHECK_FALSE(says_200(brigade.feedback(brigade.think(heard))));  // someone said it: not again
    CHECK_FALSE(says_200(brigade.feedback(brigade.think(sense(9)))));
    CHECK(says_200(brigade.feedback(brigade.think(sense(10)))) == on);  // 4 cycles since it was heard
  }
}

TEST_CASE("no-visible-fire: in range of a building it cannot see, on someone else's old news, it goes to look instead of spraying",
          "[brigade][core]") {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  BrigadeConfig c = reach_beyond_sight();
  Brigade brigade{world, graph, kMe, c};
  Fixture f;
  Sense s = f.at(4, 101);
  s.heard.push_back(from_station({FireReport{200, 1, 250, 4}}));  // fresh news from the station
  Decision d = brigade.think(s);
  CHECK(d.action == Action::kExtinguish);  // news of this cycle: it sprays
  CHECK(d.rules.empty());
  d = brigade.think(f.at(7, 101));  // three cycles later, nothing new, 200 out of its sight
  CHECK(d.rules == std::vector<std::string>{"no-visible-fire"});
  CHECK(d.action == Action::kMove);
  CHECK(d.path == std::vector<EntityId>{101, 102});  // where it can see 200
  CHECK(d.target == 200);
  // There it sees 200 burning itself: it sprays.
  Sense there = f.at(8, 102);
  there.buildings.push_back({200, 1, 300});
  d = brigade.think(there);
  CHECK(d.action == Action::kExtinguish);
  CHECK(d.rules.empty());
  CHECK(brigade.rule_counts().at("no-visible-fire") == 1);
}

TEST_CASE("stand-in-sight (a switch, off): it walks to a road from which it can see its fire, not to the edge of its reach",
          "[brigade][decision]") {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  BrigadeConfig c = reach_beyond_sight();
  Fixture f;
  Sense s = f.at(4, 100);
  s.heard.push_back(from_station({FireReport{200, 1, 250, 4}}));
  SECTION("off: the nearest road within reach") {
    Brigade brigade{world, graph, kMe, c};
    const Decision d = brigade.think(s);
    CHECK(d.action == Action::kMove);
    CHECK(d.path == std::vector<EntityId>{100, 101});
    CHECK(d.target == 200);
  }
  SECTION("on: the nearest road within sight") {
    c.stand_in_sight = true;
    Brigade brigade{world, graph, kMe, c};
    Decision d = brigade.think(s);
    CHECK(d.action == Action::kMove);
    CHECK(d.path == std::vector<EntityId>{100, 101, 102});
    CHECK(d.target == 200);
    // Stopped short in 101 (in reach) with fresh news, it sprays from there rather than walk on.
    Sense short_of = f.at(5, 101);
    short_of.heard.push_back(from_station({FireReport{200, 1, 260, 5}}));
    d = brigade.think(short_of);
    CHECK(d.action == Action::kExtinguish);
    CHECK(d.target == 200);
  }
  SECTION("on, with a slack: in sight only if that way is at most so many areas longer") {
    c.stand_in_sight = true;
    c.stand_in_sight_slack = 0;  // 102 is one area beyond 101
    Brigade strict{world, graph, kMe, c};
    CHECK(strict.think(s).path == std::vector<EntityId>{100, 101});
    c.stand_in_sight_slack = 1;
    Brigade lenient{world, graph, kMe, c};
    CHECK(lenient.think(s).path == std::vector<EntityId>{100, 101, 102});
  }
  SECTION("on, with no road within sight of the fire: within reach after all") {
    c.stand_in_sight = true;
    c.sight_range_mm = 10'000;  // no road's centre is within 10 m of 200's
    Brigade brigade{world, graph, kMe, c};
    const Decision d = brigade.think(s);
    CHECK(d.action == Action::kMove);
    CHECK(d.path == std::vector<EntityId>{100, 101});
  }
}

TEST_CASE("mop-up (off by default): it sprays the building it sprayed last cycle again while it sees it put out but warm",
          "[brigade][core]") {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  BrigadeConfig c = config();
  Fixture f;
  Sense burning = f.at(5, 102);
  burning.buildings.push_back({200, 1, 300});
  const auto put_out_at = [&](int cycle, double temperature) {
    Sense s = f.at(cycle, 102);
    s.buildings.push_back({200, 5, temperature});
    return s;
  };
  SECTION("off: a building put out is left") {
    Brigade brigade{world, graph, kMe, c};
    REQUIRE(brigade.think(burning).action == Action::kExtinguish);
    const Decision d = brigade.think(put_out_at(6, 40));
    CHECK(d.action != Action::kExtinguish);
    CHECK(d.rules.empty());
  }
  SECTION("on at 30 degrees: sprayed again while at least that warm, then left") {
    c.mop_up_temperature_c = 30;
    Brigade brigade{world, graph, kMe, c};
    REQUIRE(brigade.think(burning).action == Action::kExtinguish);
    Decision d = brigade.think(put_out_at(6, 40));
    CHECK(d.action == Action::kExtinguish);
    CHECK(d.target == 200);
    CHECK(d.rules == std::vector<std::string>{"mop-up"});
    d = brigade.think(put_out_at(7, 29));
    CHECK(d.action != Action::kExtinguish);
    CHECK(brigade.rule_counts().at("mop-up") == 1);
  }
}

TEST_CASE("relay-fires: fires it heard of lately and does not see are said after its own news, freshest first, off by default",
          "[brigade][feedback]") {
  fais::World world = grid_world();
  fais::RoadGraph graph{world.map};
  auto fires_said = [](const std::vector<fais::agent::Record>& r) {
    std::vector<std::pair<EntityId, int>> out;  // (building, seen cycle)
    for (const auto& x : r) {
      if (const auto* f = std::get_if<FireReport>(&x)) out.emplace_back(f->building, f->seen_cycle);
    }
    return out;
  };
  for (const int relay : {0, 3}) {
    BrigadeConfig c = config();
    c.relay_fires_cycles = relay;
    Brigade brigade{world, graph, kMe, c};
    Fixture f;
    // Cycle 10: the station says 200 burned at cycle 9; this brigade, on 100, cannot see it.
    Sense s = f.at(10, 100);
    s.heard.push_back(from_station({FireReport{200, 2, 400, 9}}));
    brigade.think(s);
    const auto said = fires_said(brigade.feedback(brigade.think(f.at(11, 100))));
    if (relay == 0) {
      CHECK(said.empty());
    } else {
      CHECK(said == std::vector<std::pair<EntityId, int>>{{200, 9}});  // 2 cycles old: repeated, with its seen cycle
    }
    // Cycle 14: the news is 5 cycles old, too old to repeat.
    CHECK(fires_said(brigade.feedback(brigade.think(f.at(14, 100)))).empty());
  }
}

TEST_CASE("brigade/brigade.cfg lists every fais.brigade key with its built-in default, and the map's config wins over it",
          "[brigade][config]") {
  const fais::Config file = fais::Config::load(std::filesystem::path(FAIS_SOURCE_DIR) / "brigade" / "brigade.cfg");
  for (const std::string& key : brigade_keys()) {
    INFO(key);
    CHECK(file.contains(key));
  }
  CHECK(file.size() == brigade_keys().size());  // no key the brigade does not read
  const BrigadeConfig built_in = BrigadeConfig::from(fais::Config{});
  const BrigadeConfig listed = BrigadeConfig::from(fais::Config{}, fais::Config{}, file);
  CHECK(listed.urges.critical_damage == built_in.urges.critical_damage);
  CHECK(listed.urges.critical_hp == built_in.urges.critical_hp);
  CHECK(listed.urges.hydrant_leave_fraction == Approx(built_in.urges.hydrant_leave_fraction));
  CHECK(listed.planner == built_in.planner);
  CHECK(listed.collision_detection == built_in.collision_detection);
  CHECK(listed.collision.strikes == built_in.collision.strikes);
  CHECK(listed.collision.block_cycles == built_in.collision.block_cycles);
  CHECK(listed.feedback_interval == built_in.feedback_interval);
  CHECK(listed.relay_fires_cycles == built_in.relay_fires_cycles);
  CHECK(listed.infernos_last == built_in.infernos_last);
  CHECK(listed.local_assignment == built_in.local_assignment);
  CHECK(listed.local_yield == built_in.local_yield);
  CHECK(listed.local_mission_cycles == built_in.local_mission_cycles);
  CHECK(listed.hydrant_held_cycles == built_in.hydrant_held_cycles);
  CHECK(listed.station_silence_cycles == built_in.station_silence_cycles);
  CHECK(listed.road_forget_cycles == built_in.road_forget_cycles);
  CHECK(listed.rules_off.empty());
  CHECK(listed.stale_shot_cycles == built_in.stale_shot_cycles);

  fais::Config map;
  map.set("fais.brigade.collision.strikes", "7", "map.cfg");
  map.set("fais.brigade.rule.trapped", "false", "map.cfg");
  const BrigadeConfig mapped = BrigadeConfig::from(map, fais::Config{}, file);
  CHECK(mapped.collision.strikes == 7);
  CHECK(mapped.rules_off == std::set<std::string>{"trapped"});
}

TEST_CASE("a core rule switched off by its key does not fire", "[brigade][core]") {
  // Trapped: every road out of 100 is closed, and a fire is known beyond them.
  BrigadeConfig c = config();
  for (const bool on : {true, false}) {
    BrigadeConfig with = c;
    if (!on) with.rules_off.insert("trapped");
    fais::World world = grid_world();
    const fais::RoadGraph graph(world.map);
    Brigade brigade(world, graph, kMe, with);
    Sense s = fais_test::grid::sense_at(world, kMe, 1, 100, 15000);
    s.blockades = {{9001, 101}, {9002, 103}};
    s.buildings.push_back({200, 1, 300});
    const Decision d = brigade.think(s);
    INFO("rule on: " << on);
    CHECK(d.no_path);
    CHECK((std::find(d.rules.begin(), d.rules.end(), "trapped") != d.rules.end()) == on);
  }
}

TEST_CASE("local-mission-cycles: its own assignment's missions last so long, or as the station's when 0", "[brigade][config]") {
  fais::Config station;
  station.set("station.mission-cycles", "5");
  fais::Config brigade_file;
  CHECK(BrigadeConfig::from(fais::Config{}, station, brigade_file).local_missions.mission_cycles == 10);  // the default
  brigade_file.set("fais.brigade.local-mission-cycles", "0");
  CHECK(BrigadeConfig::from(fais::Config{}, station, brigade_file).local_missions.mission_cycles == 5);
  brigade_file.set("fais.brigade.local-mission-cycles", "7");
  CHECK(BrigadeConfig::from(fais::Config{}, station, brigade_file).local_missions.mission_cycles == 7);
}
