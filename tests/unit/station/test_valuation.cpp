// Building value and the fire border's hull (issue 13, item 2) on hand-made layouts, with the
// answers worked out by hand in each case.
#include <catch2/catch.hpp>
#include <cmath>

#include "fais/station/hull.hpp"
#include "fais/station/valuation.hpp"
#include "street_map.hpp"

using fais::Point;
using fais::station::hull_value;
using fais::station::ValuationConfig;

namespace {
Point m(double x, double y) { return Point{static_cast<std::int32_t>(x * 1000), static_cast<std::int32_t>(y * 1000)}; }
}  // namespace

TEST_CASE("HV: the bisector at a corner of the fire's hull points outward, and HV is the nearest fire ahead", "[station][hull]") {
  ValuationConfig c;  // margin 10 m, reach 150 m
  // b at the origin, its burning neighbours at (-10, +-10): the hull is a triangle whose angle at
  // b opens to -x, so u = +x.
  const std::vector<Point> neighbours = {m(-10, 10), m(-10, -10)};
  SECTION("a fire 50 m ahead, 3 m off the half-line: HV = its distance, sqrt(50^2 + 3^2)") {
    const std::vector<Point> burning = {m(-10, 10), m(-10, -10), m(50, 3)};
    CHECK(hull_value(m(0, 0), neighbours, burning, c) == Approx(std::sqrt(2509.0)));
  }
  SECTION("a fire 50 m ahead but 30 m off the half-line is outside the margin: nothing ahead, HV = the reach") {
    const std::vector<Point> burning = {m(-10, 10), m(-10, -10), m(50, 30)};
    CHECK(hull_value(m(0, 0), neighbours, burning, c) == Approx(150));
  }
  SECTION("a fire behind b (along -u) does not count") {
    const std::vector<Point> burning = {m(-10, 10), m(-10, -10), m(-60, 0)};
    CHECK(hull_value(m(0, 0), neighbours, burning, c) == Approx(150));
  }
  SECTION("a fire 200 m ahead is beyond the reach") {
    const std::vector<Point> burning = {m(200, 0)};
    CHECK(hull_value(m(0, 0), neighbours, burning, c) == Approx(150));
  }
}

TEST_CASE("HV: inside the fire it is 0, alone it is the reach, beside one neighbour u points away from it", "[station][hull]") {
  ValuationConfig c;
  // b in the middle of four burning neighbours: not a corner of the hull.
  const std::vector<Point> around = {m(-10, -10), m(10, -10), m(10, 10), m(-10, 10)};
  CHECK(hull_value(m(0, 0), around, around, c) == 0);
  // No burning neighbour: an isolated fire is open on every side.
  CHECK(hull_value(m(0, 0), {}, std::vector<Point>{m(30, 0)}, c) == Approx(150));
  // One neighbour at (-10, 0): the hull is a segment, u = +x; the fire at (30, 0) is 30 m ahead.
  const std::vector<Point> one = {m(-10, 0)};
  CHECK(hull_value(m(0, 0), one, std::vector<Point>{m(-10, 0), m(30, 0)}, c) == Approx(30));
}

TEST_CASE("V(b) = beta N(b) + gamma HV(b) - alpha sum d, with N(b) the unburnt neighbours of the beliefs", "[station][value]") {
  ValuationConfig c;  // alpha 0.01, beta 1, gamma 0.02
  CHECK(fais::station::building_value(c, 3, 50, 200) == Approx(3 + 1 - 2));
  const fais::World world = fais_test::street::street_world();
  const fais::station::Neighbourhood near(world.map, 30);
  // 202 (x 25 m) has 200 (20 m), 201, 203 (10 m) and 204 (20 m) within 30 m, nearest first.
  REQUIRE(near.of(2).size() == 4);
  CHECK((near.of(2)[0] == 1 || near.of(2)[0] == 3));
  fais::agent::AgentWorld beliefs(world, 900);
  beliefs.apply(fais::agent::FireReport{201, 2, 300, 5}, 1);
  beliefs.apply(fais::agent::FireReport{202, 1, 150, 5}, 1);
  beliefs.apply(fais::agent::FireReport{204, 8, 0, 5}, 1);  // burnt out: neither burning nor unburnt
  CHECK(fais::station::unburnt_neighbours(world.map, near, beliefs, 2) == 2);  // 200 and 203
  CHECK(fais::station::believed_burning(beliefs, 201));
  CHECK_FALSE(fais::station::believed_unburnt(beliefs, 204));
  CHECK(fais::station::believed_unburnt(beliefs, 203));  // never heard of
}
