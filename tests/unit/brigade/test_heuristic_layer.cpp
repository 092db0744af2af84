// The brigade's heuristic layer (paper, section 4.1) on the hand-built grid of grid_map.hpp:
//
//   106 107 108
//   103 104 105  200 (building, door to 102 only)
//   100 101 102
//
// BFS ties go "right before up", so with nothing known 100 -> 102 is 100, 101, 102.
#include <catch2/catch.hpp>

#include <algorithm>

#include "../common/grid_map.hpp"
#include "fais/agent/road_knowledge.hpp"
#include "fais/brigade/collision_detector.hpp"
#include "fais/brigade/urges.hpp"
#include "fais/core/road_graph.hpp"

namespace {

using fais::EntityId;
using fais::RoadGraph;
using fais::brigade::BlockedEdge;
using fais::brigade::CollisionConfig;
using fais::brigade::CollisionDetector;
using fais::agent::RoadKnowledge;
using fais::brigade::Urge;
using fais_test::grid::grid_map;

std::vector<EntityId> areas(const std::optional<RoadGraph::Path>& p) { return p ? p->areas : std::vector<EntityId>{}; }

}  // namespace

TEST_CASE("collision detection removes a directed edge after two cycles without progress, and it comes back after its time",
          "[brigade][collision]") {
  const fais::Map map = grid_map();
  const RoadGraph graph(map);
  RoadKnowledge roads(graph);
  CollisionDetector detector(CollisionConfig{2, 10});
  const std::vector<EntityId> east = {100, 101, 102};

  CHECK_FALSE(detector.observe(east, 100, 5).has_value());  // one cycle stuck: could be a slow start
  const auto hit = detector.observe(east, 100, 6);
  REQUIRE(hit.has_value());
  CHECK(hit->from == 100);
  CHECK(hit->to == 101);
  CHECK(hit->until == 16);
  roads.block_edge(hit->from, hit->to, hit->until);

  CHECK(roads.is_blocked(100, 101, 6));
  CHECK_FALSE(roads.is_blocked(101, 100, 6));  // only that direction
  CHECK(areas(roads.plan(100, 102, 7)) == std::vector<EntityId>{100, 103, 104, 101, 102});
  CHECK(areas(roads.plan(101, 100, 7)) == std::vector<EntityId>{101, 100});
  CHECK(roads.is_blocked(100, 101, 15));
  CHECK_FALSE(roads.is_blocked(100, 101, 16));
  CHECK(areas(roads.plan(100, 102, 16)) == std::vector<EntityId>{100, 101, 102});
}

TEST_CASE("progress, another edge or no move starts the collision count again", "[brigade][collision]") {
  CollisionDetector detector(CollisionConfig{2, 10});
  const std::vector<EntityId> east = {100, 101, 102};
  const std::vector<EntityId> north = {100, 103};
  CHECK_FALSE(detector.observe(east, 100, 1));
  CHECK_FALSE(detector.observe(east, 101, 2));  // it moved on
  CHECK_FALSE(detector.observe(east, 100, 3));
  CHECK_FALSE(detector.observe(north, 100, 4));  // a new plan, a new edge
  CHECK(detector.strikes() == 1);
  CHECK_FALSE(detector.observe({}, 100, 5));  // it did not try to move
  CHECK(detector.strikes() == 0);
  CHECK_FALSE(detector.observe(north, 100, 6));
  CHECK(detector.observe(north, 100, 7).has_value());
  CHECK(detector.strikes() == 0);
}

TEST_CASE("critical injury pre-empts everything, then water insufficiency, a refilling brigade stays until full", "[brigade][urge]") {
  const fais::brigade::UrgeConfig config;  // damage 30, hp 3000, useful shot 330 L
  fais::brigade::BrigadeState s;
  s.water_l = 15000;
  CHECK(urge_of(s, config) == Urge::kNone);
  s.damage = 30;
  CHECK(urge_of(s, config) == Urge::kRefugeForInjury);
  s.damage = 0;
  s.hp = 3000;
  CHECK(urge_of(s, config) == Urge::kRefugeForInjury);
  s.hp = 9000;
  s.water_l = 329;
  CHECK(urge_of(s, config) == Urge::kRefill);
  s.damage = 50;  // injured and dry: the refuge, which also refills
  CHECK(urge_of(s, config) == Urge::kRefugeForInjury);
  s.damage = 0;
  s.water_l = 330;
  CHECK(urge_of(s, config) == Urge::kNone);
  s.at_refill_point = true;
  CHECK(urge_of(s, config) == Urge::kRefill);
  s.water_l = s.tank_max_l;
  CHECK(urge_of(s, config) == Urge::kNone);
  // A hydrant fills slowly: two thirds of a tank is enough there.
  s.at_hydrant = true;
  s.water_l = 9999;
  CHECK(urge_of(s, config) == Urge::kRefill);
  s.water_l = 10000;
  CHECK(urge_of(s, config) == Urge::kNone);
  CHECK(fais::brigade::to_string(Urge::kRefill) == "refill");
}
