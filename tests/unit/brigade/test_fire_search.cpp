// FAIS's search for fires (fire_search.hpp) on the street of ../station/street_map.hpp, brigades
// 500 at road 100 and 501 at road 104. K-means with k = 2 brigades makes sectors {200, 201}
// (sector 0, brigade 500's) and {202, 203, 204} (sector 1, brigade 501's).
//
//   200 201 202 203 204
//   100-101-102-103-104
//   500             501
#include <catch2/catch.hpp>

#include "../station/street_map.hpp"
#include "fais/brigade/brigade.hpp"
#include "fais/brigade/fire_search.hpp"
#include "fais/brigade/sectors.hpp"

namespace {

using fais::EntityId;
using fais::agent::Activity;
using fais::agent::AgentReport;
using fais::agent::FireReport;
using fais::agent::Record;
using fais::agent::Sense;
using fais_test::street::street_with_brigades;

Sense standing(const fais::World& world, EntityId me, EntityId at, int cycle) {
  Sense s;
  s.cycle = cycle;
  s.self.id = me;
  s.self.position = at;
  s.self.location = world.map.area(at)->centroid;
  s.self.water_l = 15000;
  return s;
}

AgentReport idle_at(EntityId agent, EntityId road, int cycle) { return AgentReport{agent, road, 15000, 10000, 0, Activity::kIdle, fais::kNoEntity, cycle}; }

}  // namespace

TEST_CASE("search: its own sector's nearest building never seen, then its nearest with stale news, then the city's stalest", "[brigade][search]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  fais::agent::AgentWorld beliefs(world, 501);
  beliefs.update(standing(world, 501, 104, 40));
  const fais::brigade::FireSearch search(world, 501, fais::brigade::SearchConfig{true, 2, 30, 10});
  CHECK(search.sector() == 1);
  const std::vector<int> hops = graph.bfs_hops(104);
  CHECK(search.goal(beliefs, graph, hops) == 204);  // never seen, one hop
  beliefs.apply(FireReport{204, 0, 0, 35}, 500);     // news 5 cycles old: searched
  CHECK(search.goal(beliefs, graph, hops) == 203);
  beliefs.apply(FireReport{203, 0, 0, 5}, 500);      // news 35 cycles old: stale, but never seen first
  CHECK(search.goal(beliefs, graph, hops) == 202);
  beliefs.apply(FireReport{202, 0, 0, 39}, 500);
  CHECK(search.goal(beliefs, graph, hops) == 203);  // then the stale one
  beliefs.apply(FireReport{203, 0, 0, 39}, 500);
  // Its sector all fresh: the city's building with the oldest news it can reach, nearest first.
  CHECK(search.goal(beliefs, graph, hops) == 201);
}

TEST_CASE("search: a known fire draws only the per-fire brigades nearest it, among those heard lately", "[brigade][search]") {
  const fais::World world = street_with_brigades();
  fais::agent::AgentWorld beliefs(world, 501);
  beliefs.update(standing(world, 501, 104, 40));
  const fais::brigade::FireSearch one(world, 501, fais::brigade::SearchConfig{true, 1, 30, 10});
  const fais::brigade::FireSearch two(world, 501, fais::brigade::SearchConfig{true, 2, 30, 10});
  // Nobody else heard of: every fire draws it.
  CHECK(one.draws_me(beliefs, 200));
  beliefs.apply(idle_at(500, 100, 38), 500);
  CHECK_FALSE(one.draws_me(beliefs, 200));  // 500 is nearer
  CHECK(two.draws_me(beliefs, 200));        // the second nearest
  CHECK(one.draws_me(beliefs, 200, 2));     // a fire that draws two (per-fire-need)
  CHECK(one.draws_me(beliefs, 203));        // 501 is nearer
  // 202 is as far from both: the lower id takes it.
  CHECK_FALSE(one.draws_me(beliefs, 202));
  // 500's news grows old: it is not counted.
  beliefs.update(standing(world, 501, 104, 49));
  CHECK(one.draws_me(beliefs, 200));
}

TEST_CASE("search on: a brigade with no mission leaves a fire that nearer brigades take, and looks at its sector instead",
          "[brigade][search]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  const std::vector<Record> said = {FireReport{200, 1, 200, 9}, idle_at(500, 100, 9)};
  for (const bool on : {false, true}) {
    INFO("search " << on);
    fais::brigade::BrigadeConfig bc;
    bc.extinguish_range_mm = 5'000;
    bc.local_assignment = false;
    bc.search.on = on;
    bc.search.per_fire = 1;
    fais::brigade::Brigade brigade(world, graph, 501, bc);
    Sense s = standing(world, 501, 104, 10);
    s.heard.push_back({500, 1, fais::agent::encode(said)});
    const auto d = brigade.think(s);
    if (on) {
      CHECK(d.plan == fais::brigade::Plan::kWander);
      REQUIRE_FALSE(d.path.empty());
      CHECK(d.path.back() == 204);  // its sector's nearest unseen building
    } else {
      CHECK(d.plan == fais::brigade::Plan::kOwnFire);
      CHECK(d.target == 200);
    }
  }
}

TEST_CASE("sectors take turns taking the brigade nearest their centre (ADF's assignAgents), not the next by id", "[brigade][search]") {
  fais::World world = street_with_brigades();
  for (auto& a : world.scenario.agents) {  // 500 now starts at the east end, 501 at the west
    if (a.id == 500) a.location = 104;
    if (a.id == 501) a.location = 100;
  }
  CHECK(fais::brigade::brigade_sector(world, 500).mine == 1);
  CHECK(fais::brigade::brigade_sector(world, 501).mine == 0);
  CHECK(fais::brigade::brigade_sector(world, 777).mine == 0);  // not a brigade of the scenario
  const auto sector = fais::brigade::brigade_sector(world, 500);
  CHECK(sector.of_building == std::vector<int>{0, 0, 1, 1, 1});
}

TEST_CASE("search: an unburnt building warm with no known fire near it is a clue, and the nearest brigades look around it first",
          "[brigade][search][clue]") {
  const fais::World world = street_with_brigades();
  const fais::RoadGraph graph(world.map);
  fais::agent::AgentWorld beliefs(world, 501);
  Sense s = standing(world, 501, 104, 40);
  s.buildings.push_back({203, 0, 30});  // warm, unburnt
  s.buildings.push_back({204, 0, 0});
  beliefs.update(s);
  const std::vector<int> hops = graph.bfs_hops(104);
  fais::brigade::SearchConfig config{true, 1, 30, 10};
  config.clue_radius_mm = 15'000;  // 202, 203 and 204 are within 15 m of 203
  const fais::brigade::FireSearch search(world, 501, config);
  CHECK(search.clue_goal(beliefs, graph, hops) == 202);  // the one it has no news of
  CHECK(search.goal(beliefs, graph, hops) == 202);       // before its sector
  // A nearer brigade is drawn instead.
  beliefs.apply(idle_at(500, 103, 40), 500);
  CHECK_FALSE(search.clue_goal(beliefs, graph, hops).has_value());
  // Explained by a fire it knows near it: no clue.
  fais::agent::AgentWorld explained(world, 501);
  explained.update(s);
  explained.apply(FireReport{202, 1, 100, 40}, 500);
  CHECK_FALSE(search.clue_goal(explained, graph, hops).has_value());
  // Cool: no clue; clues switched off: none.
  config.clue_temperature_c = 31;
  CHECK_FALSE(fais::brigade::FireSearch(world, 501, config).clue_goal(beliefs, graph, hops).has_value());
  config.clue_temperature_c = 0;
  fais::agent::AgentWorld alone(world, 501);
  alone.update(s);
  CHECK_FALSE(fais::brigade::FireSearch(world, 501, config).clue_goal(alone, graph, hops).has_value());
}
