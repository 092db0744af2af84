// What an agent believes of the roads (fais/agent/road_knowledge.hpp, shared by brigades and the
// station): plans over roads believed open, on the hand-built grid of grid_map.hpp:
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
#include "fais/core/road_graph.hpp"

namespace {

using fais::EntityId;
using fais::RoadGraph;
using fais::agent::RoadKnowledge;
using fais_test::grid::grid_map;

std::vector<EntityId> areas(const std::optional<RoadGraph::Path>& p) { return p ? p->areas : std::vector<EntityId>{}; }
bool passes(const std::optional<RoadGraph::Path>& p, EntityId area) {
  return p && std::find(p->areas.begin(), p->areas.end(), area) != p->areas.end();
}

}  // namespace

TEST_CASE("BFS plans the fewest hops over roads believed open, a road seen closed is avoided until seen open or not seen closed for a while",
          "[agent][roads]") {
  const fais::Map map = grid_map();
  const RoadGraph graph(map);
  RoadKnowledge roads(graph);
  CHECK(areas(roads.plan(100, 108, 1)) == std::vector<EntityId>{100, 101, 102, 105, 108});
  CHECK(areas(roads.plan(100, 200, 1)) == std::vector<EntityId>{100, 101, 102, 200});

  roads.mark_closed(101, 3);
  CHECK(roads.is_closed(101, 3));
  const auto around = roads.plan(100, 102, 4);
  CHECK(areas(around) == std::vector<EntityId>{100, 103, 104, 105, 102});
  CHECK_FALSE(passes(around, 101));
  // Standing in a closed road, or going to one, is still planned: the agent is there, or only
  // needs to reach it.
  CHECK(areas(roads.plan(101, 100, 4)) == std::vector<EntityId>{101, 100});
  CHECK(areas(roads.plan(100, 101, 4)) == std::vector<EntityId>{100, 101});

  // Not seen closed for 20 cycles: believed open again (the scenario may have opened it).
  CHECK(roads.is_closed(101, 22));
  CHECK_FALSE(roads.is_closed(101, 23));
  CHECK(areas(roads.plan(100, 102, 23)) == std::vector<EntityId>{100, 101, 102});
  roads.mark_closed(101, 30);
  CHECK(areas(roads.plan(100, 102, 30)) == std::vector<EntityId>{100, 103, 104, 105, 102});
  roads.mark_open(101);
  CHECK(areas(roads.plan(100, 102, 31)) == std::vector<EntityId>{100, 101, 102});
}

TEST_CASE("the nearest refuge or hydrant is the one fewest hops away over open roads, ties to the lower id", "[agent][roads]") {
  const fais::Map map = grid_map();
  const RoadGraph graph(map);
  RoadKnowledge roads(graph);
  const std::vector<EntityId> refill = {108, 200, 106};
  // From 100: 106 two hops away, 200 three, 108 four.
  CHECK(areas(roads.plan_to_nearest(100, refill, 1)) == std::vector<EntityId>{100, 103, 106});
  // 104 and 102 are both two hops away: the lower id.
  const std::vector<EntityId> tie = {104, 102};
  CHECK(areas(roads.plan_to_nearest(100, tie, 1)).back() == 102);
  roads.mark_closed(103, 1);
  // 106 is now 100, 101, 104, 107, 106 (4 hops); the building 3.
  CHECK(areas(roads.plan_to_nearest(100, refill, 2)) == std::vector<EntityId>{100, 101, 102, 200});
  // A closed goal is still a goal.
  roads.mark_closed(200, 2);
  CHECK(areas(roads.plan_to_nearest(100, refill, 3)).back() == 200);
}

TEST_CASE("what cannot be reached is no plan, and names from elsewhere that are not on the map change nothing", "[agent][roads]") {
  const fais::Map map = grid_map();
  const RoadGraph graph(map);
  RoadKnowledge roads(graph);
  roads.mark_closed(999, 1);
  roads.block_edge(100, 999, 50);
  roads.block_edge(100, 108, 50);  // not neighbours
  CHECK(roads.closed_count() == 0);
  CHECK(areas(roads.plan(100, 108, 2)).size() == 5);

  roads.mark_closed(101, 2);
  roads.mark_closed(103, 2);
  CHECK_FALSE(roads.plan(100, 108, 3).has_value());
  const std::vector<EntityId> goals = {108};
  CHECK_FALSE(roads.plan_to_nearest(100, goals, 3).has_value());
  const auto hops = roads.hops_from(100, 3);
  CHECK(hops[*graph.node_of(100)] == 0);
  CHECK(hops[*graph.node_of(108)] == -1);
  CHECK_FALSE(roads.plan(100, 999, 3).has_value());
}
