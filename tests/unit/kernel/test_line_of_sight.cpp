// fais::kernel::LineOfSight: the server's ray-cast perception (rcrs-model.md 3.4) on small maps
// whose visible sets are worked out by hand, the standing-on-a-wall rule, and the bundled sakae
// map checked against a brute-force caster.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/line_of_sight.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::EntityId;
using fais::Point;
using fais::kernel::LineOfSight;
using fais::kernel::PerceptionConfig;
using Ids = std::vector<EntityId>;

// ---- small hand-built maps --------------------------------------------------------------------

/// Counter-clockwise rectangle outline.
std::vector<Point> rect(int x0, int y0, int x1, int y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

/// An area whose edge i runs outline[i] -> outline[i+1]; `links` gives the passable edges.
template <typename A>
A area(EntityId id, std::vector<Point> outline, const std::map<std::size_t, EntityId>& links = {}) {
  A a;
  a.id = id;
  a.apexes = outline;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const auto it = links.find(i);
    a.edges.push_back(
        {outline[i], outline[(i + 1) % outline.size()], it == links.end() ? fais::kNoEntity : it->second});
  }
  const fais::Centroid c = fais::centroid(outline);
  a.centroid = {static_cast<std::int32_t>(std::lround(c.x)), static_cast<std::int32_t>(std::lround(c.y))};
  return a;
}

fais::Building building(EntityId id, std::vector<Point> outline, const std::map<std::size_t, EntityId>& doors = {}) {
  return area<fais::Building>(id, std::move(outline), doors);
}

fais::Road road(EntityId id, std::vector<Point> outline, const std::map<std::size_t, EntityId>& links = {}) {
  return area<fais::Road>(id, std::move(outline), links);
}

fais::Map make_map(std::vector<fais::Building> buildings, std::vector<fais::Road> roads) {
  fais::Map m;
  m.name = "hand-built";
  m.buildings = std::move(buildings);
  m.roads = std::move(roads);
  std::sort(m.buildings.begin(), m.buildings.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  std::sort(m.roads.begin(), m.roads.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  m.reindex();
  return m;
}

PerceptionConfig config_with(int range_mm, int ray_count) {
  PerceptionConfig c;
  c.range_mm = range_mm;
  c.ray_count = ray_count;
  return c;
}

// A street (road 10, y 10..14 m) with buildings along it. Seen from the middle of the street:
// 1 faces the street, 2 hides behind 1, 3 is off to the side within range, 4 is 35 m away,
// 5 is across the street's south edge.
constexpr EntityId kStreet = 10;
constexpr EntityId kFront = 1, kBehind = 2, kSide = 3, kFar = 4, kAcross = 5;
const Point kStreetViewer{15000, 12000};

fais::Map street_map() {
  return make_map(
      {building(kFront, rect(10000, 16000, 20000, 22000)), building(kBehind, rect(10000, 24000, 20000, 30000)),
       building(kSide, rect(30000, 16000, 36000, 20000)), building(kFar, rect(50000, 16000, 56000, 20000)),
       building(kAcross, rect(12000, 2000, 18000, 8000))},
      {road(kStreet, rect(0, 10000, 60000, 14000))});
}

// A house (building 1, 10 x 10 m) whose only doorway is 2 m of its south side, onto road 10.
// Around it: 2 north, 3 east, 5 west (all behind its walls), 4 south across the road.
constexpr EntityId kHouse = 1, kNorth = 2, kEast = 3, kSouth = 4, kWest = 5, kLane = 10;
const Point kHouseCentre{15000, 15000};

fais::Map house_map() {
  const std::vector<Point> house{{10000, 10000}, {14000, 10000}, {16000, 10000},
                                 {20000, 10000}, {20000, 20000}, {10000, 20000}};
  const std::vector<Point> lane{{0, 6000}, {30000, 6000}, {30000, 10000}, {16000, 10000}, {14000, 10000}, {0, 10000}};
  return make_map({building(kHouse, house, {{1, kLane}}), building(kNorth, rect(10000, 22000, 20000, 28000)),
                   building(kEast, rect(22000, 12000, 28000, 18000)), building(kSouth, rect(12000, 0, 18000, 4000)),
                   building(kWest, rect(2000, 12000, 8000, 18000))},
                  {road(kLane, lane, {{3, kHouse}})});
}

// ---- street ------------------------------------------------------------------------------------

TEST_CASE("LineOfSight from a street sees facing buildings but not those behind them or out of range",
          "[unit][kernel][los]") {
  const fais::Map map = street_map();
  const Ids kExpected{kFront, kSide, kAcross, kStreet};
  const LineOfSight sut(map, PerceptionConfig{});

  const Ids seen = sut.visible_areas(kStreetViewer, kStreet);

  REQUIRE(seen == kExpected);
}

TEST_CASE("LineOfSight range limits how far the rays reach", "[unit][kernel][los]") {
  const fais::Map map = street_map();
  constexpr int kShortRangeMm = 10000;  // the side building's nearest corner is 15.5 m away
  const Ids kExpected{kFront, kAcross, kStreet};
  const LineOfSight sut(map, config_with(kShortRangeMm, 72));

  const Ids seen = sut.visible_areas(kStreetViewer, kStreet);

  REQUIRE(seen == kExpected);
}

TEST_CASE("LineOfSight clear_line is stopped by a building wall but not by a road edge", "[unit][kernel][los]") {
  const fais::Map map = street_map();
  const LineOfSight sut(map, PerceptionConfig{});
  const Point kBehindFront{15000, 26000};  // inside the hidden building
  const Point kInsideFront{15000, 17000};
  const Point kOnFrontWall{15000, 16000};
  const Point kPastStreetEdge{15000, 9000};  // across the street's south edge, outside any building
  const Point kDownTheStreet{40000, 12000};

  REQUIRE_FALSE(sut.clear_line(kStreetViewer, kBehindFront));
  REQUIRE_FALSE(sut.clear_line(kStreetViewer, kInsideFront));
  REQUIRE(sut.clear_line(kStreetViewer, kOnFrontWall));
  REQUIRE(sut.clear_line(kStreetViewer, kPastStreetEdge));
  REQUIRE(sut.clear_line(kStreetViewer, kDownTheStreet));
}

TEST_CASE("LineOfSight sees a point only when it is in range and the line to it is clear", "[unit][kernel][los]") {
  const fais::Map map = street_map();
  const LineOfSight sut(map, PerceptionConfig{});
  const Point kAtRange{45000, 12000};      // exactly 30 m down the street
  const Point kBeyondRange{46000, 12000};  // 31 m
  const Point kBehindWall{15000, 17000};   // 5 m, inside a building

  REQUIRE(sut.sees_point(kStreetViewer, kAtRange, kStreet));
  REQUIRE(sut.clear_line(kStreetViewer, kBeyondRange, kStreet));
  REQUIRE_FALSE(sut.sees_point(kStreetViewer, kBeyondRange, kStreet));
  REQUIRE_FALSE(sut.sees_point(kStreetViewer, kBehindWall, kStreet));
}

// ---- rays ---------------------------------------------------------------------------------------

TEST_CASE("LineOfSight casts ray 0 towards +y and the others clockwise", "[unit][kernel][los]") {
  constexpr EntityId kPlaza = 100, kNorthward = 8, kEastward = 9;
  const fais::Map map = make_map(
      {building(kNorthward, rect(49000, 60000, 51000, 62000)), building(kEastward, rect(60000, 49000, 62000, 51000))},
      {road(kPlaza, rect(48000, 48000, 52000, 52000))});
  const Point kViewer{50000, 50000};
  const LineOfSight one_ray(map, config_with(30000, 1));
  const LineOfSight sut(map, config_with(30000, 4));
  const Ids kNorthOnly{kNorthward, kPlaza};
  const Ids kBoth{kNorthward, kEastward, kPlaza};

  REQUIRE(one_ray.visible_areas(kViewer, kPlaza) == kNorthOnly);
  REQUIRE(sut.visible_areas(kViewer, kPlaza) == kBoth);
}

TEST_CASE("LineOfSight misses a thin far building with 4 rays and sees it with 72", "[unit][kernel][los]") {
  constexpr EntityId kPlaza = 100, kKiosk = 7;
  // A 0.6 m kiosk 25 m away at bearing 45 degrees: between 4 rays' directions, on one of 72's.
  const fais::Map map =
      make_map({building(kKiosk, rect(67378, 67378, 67978, 67978))}, {road(kPlaza, rect(48000, 48000, 52000, 52000))});
  const Point kViewer{50000, 50000};
  const LineOfSight few(map, config_with(30000, 4));
  const LineOfSight sut(map, config_with(30000, 72));
  const Ids kPlazaOnly{kPlaza};
  const Ids kWithKiosk{kKiosk, kPlaza};

  REQUIRE(few.visible_areas(kViewer, kPlaza) == kPlazaOnly);
  REQUIRE(sut.visible_areas(kViewer, kPlaza) == kWithKiosk);
}

TEST_CASE("LineOfSight always sees the standing area, even when no ray reaches its outline", "[unit][kernel][los]") {
  constexpr EntityId kField = 200;
  const fais::Map map = make_map({}, {road(kField, rect(0, 0, 100000, 100000))});
  const LineOfSight sut(map, PerceptionConfig{});
  const Ids kFieldOnly{kField};
  const Ids kNothing{};

  REQUIRE(sut.visible_areas({50000, 50000}, kField) == kFieldOnly);
  REQUIRE(sut.visible_areas({50000, 50000}, fais::kNoEntity) == kNothing);
}

// ---- inside a building, and on its walls ---------------------------------------------------------

TEST_CASE("LineOfSight from inside a building sees out only through its doorway", "[unit][kernel][los]") {
  const fais::Map map = house_map();
  const Ids kExpected{kHouse, kSouth, kLane};  // the lane and the building across it, via the door
  const LineOfSight sut(map, PerceptionConfig{});

  const Ids seen = sut.visible_areas(kHouseCentre, kHouse);

  REQUIRE(seen == kExpected);
  REQUIRE_FALSE(sut.clear_line(kHouseCentre, {25000, 15000}, kHouse));
  REQUIRE(sut.clear_line(kHouseCentre, {15000, 8000}, kHouse));
}

TEST_CASE("LineOfSight viewer standing exactly on its own wall does not see through it", "[unit][kernel][los]") {
  const fais::Map map = house_map();
  const Point kOnEastWall{20000, 15000};  // the east building is 2 m beyond this wall
  const Ids kExpected{kHouse, kLane};     // the lane through the doorway, nothing east
  const LineOfSight sut(map, PerceptionConfig{});

  const Ids seen = sut.visible_areas(kOnEastWall, kHouse);

  REQUIRE(seen == kExpected);
  REQUIRE_FALSE(sut.clear_line(kOnEastWall, {23000, 15000}, kHouse));
  REQUIRE(sut.clear_line(kOnEastWall, {15000, 15000}, kHouse));
}

TEST_CASE("LineOfSight viewer on a road at a building's corner is blind only towards the building",
          "[unit][kernel][los]") {
  const fais::Map map = house_map();
  const Point kAtHouseCorner{10000, 10000};  // on the lane's north edge, at the house's south-west corner
  // West is open above the lane, south across it; north and east lie behind the house's corner.
  const Ids kExpected{kHouse, kSouth, kWest, kLane};
  const LineOfSight sut(map, PerceptionConfig{});

  const Ids seen = sut.visible_areas(kAtHouseCorner, kLane);

  REQUIRE(seen == kExpected);
  REQUIRE_FALSE(sut.clear_line(kAtHouseCorner, kHouseCentre, kLane));
  REQUIRE(sut.clear_line(kAtHouseCorner, {9000, 11000}, kLane));  // north-west, beside the house
  REQUIRE(sut.clear_line(kAtHouseCorner, {12000, 8000}, kLane));  // into the lane
}

TEST_CASE("LineOfSight wall under the viewer's feet blocks only the side away from its standing area",
          "[unit][kernel][los]") {
  constexpr EntityId kLeft = 1, kRight = 2, kBeyond = 3;
  // Two buildings sharing the wall x = 20 m (each has its own copy), and one more to the right.
  const fais::Map map =
      make_map({building(kLeft, rect(10000, 10000, 20000, 20000)), building(kRight, rect(20000, 10000, 30000, 20000)),
                building(kBeyond, rect(32000, 12000, 38000, 18000))},
               {});
  const Point kOnSharedWall{20000, 15000};
  const Point kInLeft{15000, 15000};
  const Point kInRight{25000, 15000};
  const Ids kBothTouched{kLeft, kRight};
  const LineOfSight sut(map, PerceptionConfig{});

  REQUIRE(sut.visible_areas(kOnSharedWall, kLeft) == kBothTouched);
  REQUIRE(sut.clear_line(kOnSharedWall, kInLeft, kLeft));
  REQUIRE_FALSE(sut.clear_line(kOnSharedWall, kInRight, kLeft));
  REQUIRE(sut.clear_line(kOnSharedWall, kInRight, kRight));
  REQUIRE_FALSE(sut.clear_line(kOnSharedWall, kInLeft, kRight));
  // With no standing area the server's rule applies: a wall at distance 0 is ignored.
  REQUIRE(sut.clear_line(kOnSharedWall, kInLeft));
  REQUIRE(sut.clear_line(kOnSharedWall, kInRight));
}

// ---- config ---------------------------------------------------------------------------------------

TEST_CASE("PerceptionConfig reads the perception.los keys and keeps defaults for absent ones", "[unit][kernel][los]") {
  fais::Config config;
  config.set("perception.los.max-distance", "60000");
  config.set("perception.los.precision.damage", "100");
  constexpr int kRangeMm = 60000, kRays = 72, kHp = 1000, kDamage = 100;

  const PerceptionConfig sut = PerceptionConfig::from(config);

  REQUIRE(sut.range_mm == kRangeMm);
  REQUIRE(sut.ray_count == kRays);
  REQUIRE(sut.hp_precision == kHp);
  REQUIRE(sut.damage_precision == kDamage);
}

TEST_CASE("PerceptionConfig rejects a ray count that is not positive, naming where it was set", "[unit][kernel][los]") {
  fais::Config config;
  config.set("perception.los.ray-count", "0", "perception.cfg");

  std::string message;
  try {
    PerceptionConfig::from(config);
  } catch (const fais::InputError& e) {
    message = e.what();
  }

  REQUIRE_THAT(message, StartsWith("perception.cfg:0: perception.los.ray-count"));
  REQUIRE_THAT(message, Contains("positive"));
  REQUIRE_THROWS_AS(LineOfSight(fais::Map{}, config_with(30000, 0)), fais::InputError);
}

TEST_CASE("round_reading rounds half up to the precision as the server does", "[unit][kernel][los]") {
  constexpr int kHpPrecision = 1000;

  REQUIRE(fais::kernel::round_reading(1499, kHpPrecision) == 1000);
  REQUIRE(fais::kernel::round_reading(1500, kHpPrecision) == 2000);
  REQUIRE(fais::kernel::round_reading(10000, kHpPrecision) == 10000);
  REQUIRE(fais::kernel::round_reading(24, 50) == 0);
  REQUIRE(fais::kernel::round_reading(25, 50) == 50);
  REQUIRE(fais::kernel::round_reading(7, 1) == 7);
}

// ---- sakae ------------------------------------------------------------------------------------------

const fais::World& sakae() {
  static const fais::World world = fais::gis::load_map_folder(std::filesystem::path(FAIS_SOURCE_DIR) / "maps/sakae");
  return world;
}

double distance_to_segment(Point p, Point a, Point b) {
  const double ex = static_cast<double>(b.x) - a.x, ey = static_cast<double>(b.y) - a.y;
  const double px = static_cast<double>(p.x) - a.x, py = static_cast<double>(p.y) - a.y;
  const double len2 = ex * ex + ey * ey;
  const double s = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - s * ex, py - s * ey);
}

std::vector<const fais::Area*> all_areas(const fais::Map& map) {
  std::vector<const fais::Area*> out;
  for (const auto& b : map.buildings) out.push_back(&b);
  for (const auto& r : map.roads) out.push_back(&r);
  return out;
}

bool on_any_edge(const fais::Map& map, Point p) {
  for (const fais::Area* a : all_areas(map)) {
    for (const auto& e : a->edges) {
      if (distance_to_segment(p, e.start, e.end) == 0) return true;
    }
  }
  return false;
}

// The server's algorithm written out plainly: every edge against every ray, hits sorted by
// distance, stopping at the first wall (ties at the wall's distance included, as FAIS decides).
Ids brute_force_visible(const fais::Map& map, Point o, EntityId standing_in, const PerceptionConfig& config) {
  struct Line {
    Point a, b;
    EntityId area;
    bool wall;
  };
  std::vector<Line> lines;
  for (const auto& b : map.buildings) {
    for (const auto& e : b.edges) lines.push_back({e.start, e.end, b.id, !e.passable()});
  }
  for (const auto& r : map.roads) {
    for (const auto& e : r.edges) lines.push_back({e.start, e.end, r.id, false});
  }
  std::erase_if(lines, [&](const Line& l) { return distance_to_segment(o, l.a, l.b) > config.range_mm + 1.0; });
  Ids out{standing_in};
  const double step = std::numbers::pi * 2 / config.ray_count;
  for (int i = 0; i < config.ray_count; ++i) {
    const double dx = std::sin(i * step), dy = std::cos(i * step);
    std::vector<std::pair<double, const Line*>> hits;
    for (const Line& l : lines) {
      const double px = static_cast<double>(l.a.x) - o.x, py = static_cast<double>(l.a.y) - o.y;
      const double ex = static_cast<double>(l.b.x) - l.a.x, ey = static_cast<double>(l.b.y) - l.a.y;
      const double denom = dx * ey - dy * ex;
      if (denom == 0) continue;
      const double t = (px * ey - py * ex) / denom;
      const double u = (px * dy - py * dx) / denom;
      if (t > 0 && t <= config.range_mm && u >= 0 && u <= 1) hits.emplace_back(t, &l);
    }
    std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    double wall_t = std::numeric_limits<double>::infinity();
    for (const auto& [t, l] : hits) {
      if (t > wall_t + 1e-6) break;
      out.push_back(l->area);
      if (l->wall) wall_t = std::min(wall_t, t);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

TEST_CASE("LineOfSight on sakae sees the standing area and only areas with a point within range",
          "[unit][kernel][los]") {
  const fais::Map& map = sakae().map;
  const PerceptionConfig config =
      PerceptionConfig::from(fais::gis::load_map_config(std::filesystem::path(FAIS_SOURCE_DIR) / "maps/sakae"));
  const LineOfSight sut(map, config);
  constexpr double kToleranceMm = 1e-6;

  std::size_t total_seen = 0;
  for (const fais::Area* viewer : all_areas(map)) {
    const Ids seen = sut.visible_areas(viewer->centroid, viewer->id);

    REQUIRE(std::is_sorted(seen.begin(), seen.end()));
    REQUIRE(std::adjacent_find(seen.begin(), seen.end()) == seen.end());
    REQUIRE(std::binary_search(seen.begin(), seen.end(), viewer->id));
    for (const EntityId id : seen) {
      if (id == viewer->id) continue;
      const fais::Area* a = map.area(id);
      REQUIRE(a != nullptr);
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& e : a->edges) nearest = std::min(nearest, distance_to_segment(viewer->centroid, e.start, e.end));
      INFO("viewer " << viewer->id << " sees " << id << " at " << nearest << " mm");
      REQUIRE(nearest <= config.range_mm + kToleranceMm);
    }
    total_seen += seen.size();
  }
  // A city block from a street sees dozens of areas; a sanity floor against a caster that
  // silently sees nothing but the standing area.
  REQUIRE(total_seen > 3 * all_areas(map).size());
}

TEST_CASE("LineOfSight on sakae agrees with brute-force ray casting from sampled area centres", "[unit][kernel][los]") {
  const fais::Map& map = sakae().map;
  const PerceptionConfig config{};
  const LineOfSight sut(map, config);
  constexpr std::size_t kEvery = 9;
  const auto areas = all_areas(map);

  std::size_t compared = 0;
  for (std::size_t i = 0; i < areas.size(); i += kEvery) {
    const fais::Area* viewer = areas[i];
    // A centre exactly on an edge is the standing-on-a-wall case, which the plain caster lacks.
    if (on_any_edge(map, viewer->centroid)) continue;
    INFO("viewer " << viewer->id);

    REQUIRE(sut.visible_areas(viewer->centroid, viewer->id) ==
            brute_force_visible(map, viewer->centroid, viewer->id, config));
    ++compared;
  }
  REQUIRE(compared > areas.size() / kEvery / 2);
}

}  // namespace
