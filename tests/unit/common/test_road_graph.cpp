// fais::RoadGraph on a hand-built map whose paths and lengths are worked out by hand.
//
// A 3 x 3 grid of 10 m square roads, ids 100 + 3 * row + column, with a building to the right of
// the bottom-right road 102:
//
//   y=30 m  +------+------+------+
//           | 106  | 107  | 108  |
//   y=20 m  +------+------+------+-----------+
//           | 103  | 104  | 105  |   200     |  building [30,50] x [0,20] m,
//   y=10 m  +------+------+------+ ..wall    |  door (30,0)-(30,10) to 102 only
//           | 100  | 101  | 102  D           |
//   y=0     +------+------+------+-----------+
//           x=0    10     20     30          50 m
//
// Each square lists its sides counter-clockwise from the bottom (bottom, right, top, left), so
// BFS tie-breaking by arc index is "right before up". Road -> road arcs are 5 m + 5 m = 10 000 mm.
// Road 102 (centroid (25,5)) -> door midpoint (30,5) -> building centroid (40,10):
// 5 000 + sqrt(10 000^2 + 5 000^2) = 5 000 + 5 000 sqrt(5) mm.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "fais/core/road_graph.hpp"
#include "grid_map.hpp"

namespace {

using fais::AreaEdge;
using fais::EntityId;
using fais::kNoEntity;
using fais::Point;
using fais::RoadGraph;

using namespace fais_test::grid;

/// Every consecutive pair is joined by an arc that is not blocked, and the lengths add up.
void require_chain(const RoadGraph& g, const RoadGraph::Path& p, const RoadGraph::ArcMask& blocked = {}) {
  double length = 0;
  for (std::size_t i = 0; i + 1 < p.areas.size(); ++i) {
    const auto arc = g.arc_between(p.areas[i], p.areas[i + 1]);
    REQUIRE(arc.has_value());
    REQUIRE_FALSE((*arc < blocked.size() && blocked[*arc]));
    length += g.arc(*arc).length_mm;
  }
  REQUIRE(p.length_mm == Approx(length));
}

std::vector<EntityId> ids(std::initializer_list<EntityId> l) { return l; }

TEST_CASE("RoadGraph has a node per area and an arc per passable edge", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  constexpr std::size_t kNodes = 10;
  constexpr std::size_t kArcs = 2 * 12 + 2;  // 12 road-road adjacencies both ways, one door both ways

  const RoadGraph sut(map);

  REQUIRE(sut.node_count() == kNodes);
  REQUIRE(sut.arc_count() == kArcs);
  REQUIRE(sut.is_building(*sut.node_of(kBuilding)));
  REQUIRE_FALSE(sut.is_building(*sut.node_of(road_id(0, 0))));
  REQUIRE_FALSE(sut.node_of(999).has_value());
}

TEST_CASE("RoadGraph numbers nodes in ascending id order", "[unit][road_graph]") {
  const fais::Map map = grid_map();

  const RoadGraph sut(map);

  for (RoadGraph::Node n = 0; n + 1 < sut.node_count(); ++n) REQUIRE(sut.id_of(n) < sut.id_of(n + 1));
  for (RoadGraph::Node n = 0; n < sut.node_count(); ++n) REQUIRE(*sut.node_of(sut.id_of(n)) == n);
}

TEST_CASE("RoadGraph arc length walks centroid, door midpoint, neighbour centroid", "[unit][road_graph]") {
  const fais::Map map = grid_map();

  const RoadGraph sut(map);
  const auto road_arc = sut.arc_between(road_id(0, 0), road_id(1, 0));
  const auto door_arc = sut.arc_between(road_id(2, 0), kBuilding);
  const auto back_arc = sut.arc_between(kBuilding, road_id(2, 0));

  REQUIRE(road_arc.has_value());
  REQUIRE(door_arc.has_value());
  REQUIRE(back_arc.has_value());
  REQUIRE(sut.arc(*road_arc).length_mm == Approx(kRoadArcMm));
  REQUIRE(sut.arc(*door_arc).length_mm == Approx(kDoorArcMm));
  REQUIRE(sut.arc(*back_arc).length_mm == Approx(kDoorArcMm));
  REQUIRE(sut.arc(*door_arc).to == *sut.node_of(kBuilding));
  REQUIRE_FALSE(sut.arc_between(road_id(0, 0), road_id(1, 1)).has_value());  // diagonal: no shared edge
  REQUIRE_FALSE(sut.arc_between(road_id(2, 1), kBuilding).has_value());      // a wall, not a door
}

TEST_CASE("RoadGraph shortest path to the building is the unique bottom row", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  const auto kExpected = ids({100, 101, 102, kBuilding});
  const double kExpectedMm = 2 * kRoadArcMm + kDoorArcMm;

  const auto path = sut.shortest_path(road_id(0, 0), kBuilding);

  REQUIRE(path.has_value());
  REQUIRE(path->areas == kExpected);
  REQUIRE(path->length_mm == Approx(kExpectedMm));
}

TEST_CASE("RoadGraph BFS breaks ties by arc index, right before up", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  // Six 4-hop paths lead from 100 to 108; the lowest arcs go right first: 100 101 102 105 108.
  const auto kExpected = ids({100, 101, 102, 105, 108});
  const double kExpectedMm = 4 * kRoadArcMm;

  const auto path = sut.bfs_path(road_id(0, 0), road_id(2, 2));

  REQUIRE(path.has_value());
  REQUIRE(path->areas == kExpected);
  REQUIRE(path->length_mm == Approx(kExpectedMm));
}

TEST_CASE("RoadGraph shortest path across the grid has the Manhattan length", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  const double kExpectedMm = 4 * kRoadArcMm;

  const auto path = sut.shortest_path(road_id(0, 0), road_id(2, 2));

  REQUIRE(path.has_value());
  REQUIRE(path->areas.size() == 5);
  REQUIRE(path->areas.front() == road_id(0, 0));
  REQUIRE(path->areas.back() == road_id(2, 2));
  REQUIRE(path->length_mm == Approx(kExpectedMm));
  require_chain(sut, *path);
}

TEST_CASE("RoadGraph path from an area to itself is that area alone", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  const auto kExpected = ids({104});

  const auto bfs = sut.bfs_path(104, 104);
  const auto shortest = sut.shortest_path(104, 104);

  REQUIRE(bfs.has_value());
  REQUIRE(bfs->areas == kExpected);
  REQUIRE(bfs->length_mm == 0.0);
  REQUIRE(shortest.has_value());
  REQUIRE(shortest->areas == kExpected);
  REQUIRE(shortest->length_mm == 0.0);
}

TEST_CASE("RoadGraph bfs_hops counts hops from a road to every area", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  const std::vector<std::pair<EntityId, int>> kExpected{{100, 0}, {101, 1}, {102, 2}, {103, 1}, {104, 2},
                                                        {105, 3}, {106, 2}, {107, 3}, {108, 4}, {kBuilding, 3}};

  const std::vector<int> hops = sut.bfs_hops(road_id(0, 0));

  REQUIRE(hops.size() == sut.node_count());
  for (const auto& [id, expected] : kExpected) {
    INFO("area " << id);
    REQUIRE(hops[*sut.node_of(id)] == expected);
  }
}

TEST_CASE("RoadGraph bfs_hops from an unknown id reaches nothing", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);

  const std::vector<int> hops = sut.bfs_hops(999);

  REQUIRE(hops.size() == sut.node_count());
  REQUIRE(std::all_of(hops.begin(), hops.end(), [](int h) { return h == -1; }));
}

TEST_CASE("RoadGraph blocked arc reroutes BFS and shortest path", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  RoadGraph::ArcMask blocked(sut.arc_count(), false);
  blocked[*sut.arc_between(101, 102)] = true;
  // BFS: 101's right arc is gone, so 102 is reached from 105 (100 101 104 105 102 200).
  const auto kExpected = ids({100, 101, 104, 105, 102, kBuilding});
  const double kExpectedMm = 4 * kRoadArcMm + kDoorArcMm;

  const auto bfs = sut.bfs_path(100, kBuilding, blocked);
  const auto shortest = sut.shortest_path(100, kBuilding, blocked);

  REQUIRE(bfs.has_value());
  REQUIRE(bfs->areas == kExpected);
  REQUIRE(bfs->length_mm == Approx(kExpectedMm));
  REQUIRE(shortest.has_value());
  REQUIRE(shortest->length_mm == Approx(kExpectedMm));
  REQUIRE(shortest->areas.size() == kExpected.size());
  require_chain(sut, *shortest, blocked);
  REQUIRE(sut.bfs_hops(100, blocked)[*sut.node_of(kBuilding)] == 5);
}

TEST_CASE("RoadGraph blocking an arc leaves the opposite direction open", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  RoadGraph::ArcMask blocked(sut.arc_count(), false);
  blocked[*sut.arc_between(101, 102)] = true;
  const auto kExpected = ids({102, 101});

  const auto path = sut.bfs_path(102, 101, blocked);

  REQUIRE(path.has_value());
  REQUIRE(path->areas == kExpected);
}

TEST_CASE("RoadGraph blocking the only door makes the building unreachable", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  RoadGraph::ArcMask blocked(sut.arc_count(), false);
  blocked[*sut.arc_between(102, kBuilding)] = true;

  const auto bfs = sut.bfs_path(100, kBuilding, blocked);
  const auto shortest = sut.shortest_path(100, kBuilding, blocked);
  const auto hops = sut.bfs_hops(100, blocked);

  REQUIRE_FALSE(bfs.has_value());
  REQUIRE_FALSE(shortest.has_value());
  REQUIRE(hops[*sut.node_of(kBuilding)] == -1);
  REQUIRE(sut.bfs_path(kBuilding, 100, blocked).has_value());  // leaving still works
}

TEST_CASE("RoadGraph a mask shorter than the arc list blocks only what it covers", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);
  // Arc 0 is the first passable side of the lowest id, 100's right side to 101; the mask covers
  // only it. BFS then leaves 100 upwards, and 104 finds 101 (its bottom side) before 105.
  REQUIRE(sut.arc_between(100, 101) == RoadGraph::ArcIndex{0});
  const RoadGraph::ArcMask short_mask(1, true);
  const auto kExpected = ids({100, 103, 104, 101, 102, kBuilding});

  const auto path = sut.bfs_path(100, kBuilding, short_mask);

  REQUIRE(path.has_value());
  REQUIRE(path->areas == kExpected);
  REQUIRE(sut.bfs_path(101, 102, short_mask).has_value());  // arcs past the mask stay open
}

TEST_CASE("RoadGraph shortest path takes more hops when they are shorter, BFS fewer", "[unit][road_graph]") {
  fais::Map map = grid_map();
  // Move 101's centre 90 m north of its square: both arcs through 101 become ~95 m long, so the
  // shortest way from 100 to 102 is round the top, 100 103 104 105 102, four 10 m arcs.
  constexpr Point kFarCentre{15'000, 95'000};
  map.road(101)->centroid = kFarCentre;
  const double kViaFar = 2 * (5'000.0 + std::hypot(5'000.0, 90'000.0));
  const auto kShortest = ids({100, 103, 104, 105, 102});
  const double kShortestMm = 4 * kRoadArcMm;
  const auto kFewestHops = ids({100, 101, 102});

  const RoadGraph sut(map);
  const auto shortest = sut.shortest_path(100, 102);
  const auto bfs = sut.bfs_path(100, 102);

  REQUIRE(shortest.has_value());
  REQUIRE(shortest->areas == kShortest);
  REQUIRE(shortest->length_mm == Approx(kShortestMm));
  REQUIRE(bfs.has_value());
  REQUIRE(bfs->areas == kFewestHops);
  REQUIRE(bfs->length_mm == Approx(kViaFar));
}

TEST_CASE("RoadGraph unknown endpoints give nullopt", "[unit][road_graph]") {
  const fais::Map map = grid_map();
  const RoadGraph sut(map);

  REQUIRE_FALSE(sut.bfs_path(100, 999).has_value());
  REQUIRE_FALSE(sut.bfs_path(999, 100).has_value());
  REQUIRE_FALSE(sut.shortest_path(100, 999).has_value());
  REQUIRE_FALSE(sut.arc_between(999, 100).has_value());
}

TEST_CASE("RoadGraph finds an isolated area in its own component and unreachable", "[unit][road_graph]") {
  fais::Map map = grid_map();
  constexpr EntityId kIsolated = 300;
  map.roads.push_back(make_area<fais::Road>(kIsolated, {{0, 40'000}, {kCell, 40'000}, {kCell, 50'000}, {0, 50'000}},
                                            {kNoEntity, kNoEntity, kNoEntity, kNoEntity}, {5'000, 45'000}));
  map.reindex();

  const RoadGraph sut(map);
  const auto components = sut.components();

  REQUIRE(components.count == 2);
  REQUIRE(components.of_node[*sut.node_of(kIsolated)] != components.of_node[*sut.node_of(100)]);
  REQUIRE(components.of_node[*sut.node_of(kBuilding)] == components.of_node[*sut.node_of(100)]);
  REQUIRE_FALSE(sut.bfs_path(100, kIsolated).has_value());
  REQUIRE_FALSE(sut.shortest_path(kIsolated, 100).has_value());
  REQUIRE(sut.bfs_hops(100)[*sut.node_of(kIsolated)] == -1);
}

TEST_CASE("RoadGraph joins a one-sided doorway into one weak component", "[unit][road_graph]") {
  fais::Map map;
  constexpr EntityId kA = 1, kB = 2;
  map.roads.push_back(make_area<fais::Road>(kA, {{0, 0}, {kCell, 0}, {kCell, kCell}, {0, kCell}},
                                            {kNoEntity, kB, kNoEntity, kNoEntity}, {5'000, 5'000}));
  map.roads.push_back(make_area<fais::Road>(kB, {{kCell, 0}, {2 * kCell, 0}, {2 * kCell, kCell}, {kCell, kCell}},
                                            {kNoEntity, kNoEntity, kNoEntity, kNoEntity}, {15'000, 5'000}));
  map.reindex();

  const RoadGraph sut(map);

  REQUIRE(sut.arc_count() == 1);
  REQUIRE(sut.components().count == 1);
  REQUIRE(sut.bfs_path(kA, kB).has_value());
  REQUIRE_FALSE(sut.bfs_path(kB, kA).has_value());
}

TEST_CASE("RoadGraph skips a neighbour that is not an area of the map", "[unit][road_graph]") {
  fais::Map map;
  constexpr EntityId kA = 1, kMissing = 77;
  map.roads.push_back(make_area<fais::Road>(kA, {{0, 0}, {kCell, 0}, {kCell, kCell}, {0, kCell}},
                                            {kNoEntity, kMissing, kNoEntity, kNoEntity}, {5'000, 5'000}));
  map.reindex();

  const RoadGraph sut(map);

  REQUIRE(sut.node_count() == 1);
  REQUIRE(sut.arc_count() == 0);
  REQUIRE(sut.components().count == 1);
}

}  // namespace
