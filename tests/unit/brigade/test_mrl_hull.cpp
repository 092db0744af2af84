// B3 MRL-Hull's fire logic (fais/brigade/mrl_hull.hpp) on hand-made layouts of 10 m square
// buildings: clusters, the border ring, the controllability test with its hysteresis, and the
// target choices worked out by hand.
#include <catch2/catch.hpp>

#include "fais/brigade/mrl_hull.hpp"

namespace {

using fais::EntityId;
using fais::Point;
using fais::brigade::MrlConfig;
using fais::brigade::MrlHull;

/// A 10 m square wooden building, one floor, 100 m^2, its south-west corner at (x, y) metres.
fais::Building square(EntityId id, int x_m, int y_m) {
  fais::Building b;
  b.id = id;
  const int x = x_m * 1000;
  const int y = y_m * 1000;
  b.apexes = {{x, y}, {x + 10000, y}, {x + 10000, y + 10000}, {x, y + 10000}};
  for (std::size_t i = 0; i < 4; ++i) b.edges.push_back({b.apexes[i], b.apexes[(i + 1) % 4], fais::kNoEntity});
  b.centroid = {x + 5000, y + 5000};
  b.ground_area_m2 = 100;
  b.area_m2 = 100;
  return b;
}

fais::World world_of(std::vector<fais::Building> buildings) {
  fais::World w;
  w.map.buildings = std::move(buildings);
  w.map.extent = {400000, 400000};
  w.map.reindex();
  w.scenario.agents.push_back({1, fais::AgentKind::kFireBrigade, 0});
  return w;
}

fais::agent::AgentWorld seeing(const fais::World& w, int cycle, const std::vector<std::tuple<EntityId, int, double>>& fires) {
  fais::agent::AgentWorld beliefs(w, 1);
  fais::agent::Sense s;
  s.cycle = cycle;
  s.self.id = 1;
  for (const auto& [id, fieryness, temperature] : fires) s.buildings.push_back({id, fieryness, temperature});
  beliefs.update(s);
  return beliefs;
}

}  // namespace

TEST_CASE("B3 clusters fires whose outlines come within 30 m, each cluster with its hull", "[brigade][b3]") {
  // A at 0 m, B 25 m east of A's edge (linked), C 300 m away (alone).
  const fais::World w = world_of({square(1, 0, 0), square(2, 35, 0), square(3, 300, 300)});
  const auto beliefs = seeing(w, 1, {{1, 1, 100}, {2, 2, 300}, {3, 1, 100}});
  const auto clusters = fais::brigade::fire_clusters(w, beliefs, MrlConfig{});
  REQUIRE(clusters.size() == 2);
  CHECK(clusters[0].fires == std::vector<EntityId>{1, 2});
  CHECK(clusters[1].fires == std::vector<EntityId>{3});
  // The hull of A and B is the 45 m x 10 m box; energy = T x 1.1 x 100 m^2 x 3 m (wood).
  CHECK(clusters[0].hull.size() == 4);
  CHECK(clusters[0].centre == Point{22500, 5000});
  CHECK(clusters[0].energy == Approx((100 + 300) * 330.0));
}

TEST_CASE("B3's border ring leaves out the middle of a burning block", "[brigade][b3]") {
  // A 3 x 3 block, 15 m apart: the middle building (5) has every apex inside the hull x 0.9.
  std::vector<fais::Building> block;
  std::vector<std::tuple<EntityId, int, double>> fires;
  for (int i = 0; i < 9; ++i) {
    block.push_back(square(i + 1, 15 * (i % 3), 15 * (i / 3)));
    fires.emplace_back(i + 1, 2, 400);
  }
  const fais::World w = world_of(block);
  const auto clusters = fais::brigade::fire_clusters(w, seeing(w, 1, fires), MrlConfig{});
  REQUIRE(clusters.size() == 1);
  CHECK(clusters[0].border == std::vector<EntityId>{1, 2, 3, 4, 6, 7, 8, 9});
}

TEST_CASE("B3's controllability test, and the stricter test after a cluster was out of control", "[brigade][b3]") {
  const MrlConfig c;
  // 2 brigades x 1000 l = 2000. 90 000 / 50 = 1800: controllable; / 20 = 4500: not again yet.
  CHECK(fais::brigade::controllable(90000, 2, 1000, false, c));
  CHECK_FALSE(fais::brigade::controllable(90000, 2, 1000, true, c));
  CHECK(fais::brigade::controllable(30000, 2, 1000, true, c));  // 1500 < 2000
  CHECK_FALSE(fais::brigade::controllable(110000, 2, 1000, false, c));  // 2200
}

TEST_CASE("B3 on a controllable cluster takes the just-ignited building before a burning one as near, and abandons old fires",
          "[brigade][b3]") {
  // Two buildings 15 m either side of the brigade at (50 m, 5 m), 20 m apart: one cluster, both in
  // range, so no distance term; the same size and material: fuel share 1 for both.
  const fais::World w = world_of({square(1, 30, 0), square(2, 60, 0)});
  const Point me{50000, 5000};
  MrlHull mrl(w, 10, 1000, 50000);
  // Heating (1) and just seen: 200 - (6 + 72) + 100/50 - 25 = 99. Building 1 is not burning yet.
  const auto first = seeing(w, 1, {{1, 0, 30}, {2, 1, 100}});
  CHECK(mrl.zju_cost(first, 2, me, 1.0) == Approx(99));
  CHECK(mrl.choose_target(first, me) == EntityId{2});
  // At cycle 40 building 1 burns (2): 200 + (25 + 55) + 2 - 25 = 257. Building 2, first seen
  // burning 39 cycles ago, is old: 99 - 7 (the last target) + 2000. The new fire is taken.
  const auto later = seeing(w, 40, {{1, 2, 100}, {2, 1, 100}});
  CHECK(mrl.zju_cost(later, 1, me, 1.0) == Approx(257));
  CHECK(mrl.zju_cost(later, 2, me, 1.0) == Approx(2092));
  CHECK(mrl.choose_target(later, me) == EntityId{1});
}

TEST_CASE("B3 on an uncontrollable cluster works the border that faces the most valuable region", "[brigade][b3]") {
  // A burning row west (10-40 m) and a big unburnt district east (300-390 m): the best region is
  // east, so the border building at the east end (3) is chosen, though the brigade stands west.
  std::vector<fais::Building> buildings = {square(1, 10, 100), square(2, 25, 100), square(3, 40, 100)};
  for (int i = 0; i < 6; ++i) {
    fais::Building b = square(10 + i, 300 + 15 * (i % 3), 100 + 15 * (i / 3));
    b.floors = 10;
    buildings.push_back(b);
  }
  const fais::World w = world_of(buildings);
  MrlHull mrl(w, 1, 1000, 50000);
  // Energy 3 x 1000 x 330 = 990 000: / 50 = 19 800 > 1 x 1000, out of control.
  const auto beliefs = seeing(w, 1, {{1, 2, 1000}, {2, 2, 1000}, {3, 2, 1000}});
  CHECK(mrl.best_region(beliefs) == Point{350000, 150000});
  CHECK(mrl.choose_target(beliefs, Point{0, 105000}) == EntityId{3});
}
