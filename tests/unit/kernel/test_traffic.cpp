// fais::kernel::Traffic on hand-built maps whose positions are worked out by hand, and on sakae.
//
// Chain: six 10 m square roads 1..6 in a row, road i = [10(i-1), 10i] x [0, 10] m, centroid
// (10i - 5, 5) m, doors at x = 10, 20, ... m, y = 5 m. A middle road's axis runs door to door:
// length 10 m, width 100 m^2 / 10 m = 10 m -> floor(10 / 3) = 3 lanes -> 1 per direction ->
// capacity 1 * floor(10 / 5) = 2 per direction.
//
// Bottleneck: wide road 1 = [0, 20] x [0, 12] m, narrow road 2 = [20, 30] x [4.5, 7.5] m,
// wide road 3 = [30, 70] x [0, 12] m; doors at (20, 6) and (30, 6) m. The narrow road is 10 m
// long and 3 m wide -> 1 lane -> 1 per direction -> capacity 2 per direction. Road 3 is a dead
// end: axis from its door (30, 6) to the farthest apex (70, 0), 40.45 m -> capacity 8.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/traffic.hpp"

namespace Catch {
template <>
struct StringMaker<fais::Point> {
  static std::string convert(const fais::Point& p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; }
};
}  // namespace Catch

namespace {

using fais::AreaEdge;
using fais::EntityId;
using fais::kNoEntity;
using fais::Point;
using fais::kernel::AgentPlacement;
using fais::kernel::Heading;
using fais::kernel::MoveOutcome;
using fais::kernel::MoveRequest;
using fais::kernel::RoadClosure;
using fais::kernel::StopCause;
using fais::kernel::Traffic;
using fais::kernel::TrafficConfig;

constexpr std::int32_t kCell = 10'000;  // mm
constexpr int kDefaultDistanceMm = 40'000;

fais::Road make_road(EntityId id, std::vector<Point> outline, std::vector<EntityId> neighbours, Point centre) {
  fais::Road r;
  r.id = id;
  r.apexes = outline;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    r.edges.push_back(AreaEdge{outline[i], outline[(i + 1) % outline.size()], neighbours[i]});
  }
  r.centroid = centre;
  return r;
}

fais::Map chain_map(int roads = 6) {
  fais::Map map;
  for (EntityId i = 1; i <= roads; ++i) {
    const std::int32_t x0 = (i - 1) * kCell, x1 = i * kCell;
    map.roads.push_back(make_road(i, {{x0, 0}, {x1, 0}, {x1, kCell}, {x0, kCell}},
                                  {kNoEntity, i < roads ? i + 1 : kNoEntity, kNoEntity, i > 1 ? i - 1 : kNoEntity},
                                  {x1 - kCell / 2, kCell / 2}));
  }
  map.reindex();
  return map;
}

constexpr EntityId kWest = 1, kNarrow = 2, kEast = 3;
constexpr Point kWestCentre{10'000, 6'000};
constexpr Point kNarrowCentre{25'000, 6'000};
constexpr Point kEastCentre{50'000, 6'000};

fais::Map bottleneck_map() {
  fais::Map map;
  map.roads.push_back(make_road(kWest, {{0, 0}, {20'000, 0}, {20'000, 4'500}, {20'000, 7'500}, {20'000, 12'000}, {0, 12'000}},
                                {kNoEntity, kNoEntity, kNarrow, kNoEntity, kNoEntity, kNoEntity}, kWestCentre));
  map.roads.push_back(make_road(kNarrow, {{20'000, 4'500}, {30'000, 4'500}, {30'000, 7'500}, {20'000, 7'500}},
                                {kNoEntity, kEast, kNoEntity, kWest}, kNarrowCentre));
  map.roads.push_back(make_road(kEast, {{30'000, 0}, {70'000, 0}, {70'000, 12'000}, {30'000, 12'000}, {30'000, 7'500}, {30'000, 4'500}},
                                {kNoEntity, kNoEntity, kNoEntity, kNoEntity, kNarrow, kNoEntity}, kEastCentre));
  map.reindex();
  return map;
}

/// The rest of the bottleneck route from where an agent stands.
std::vector<EntityId> eastward_from(EntityId area) {
  std::vector<EntityId> path;
  for (EntityId a = area; a <= kEast; ++a) path.push_back(a);
  return path;
}

/// Whether p is inside the outline or within tol_mm of it.
bool inside(const fais::Area& area, Point p, double tol_mm) {
  bool in = false;
  const std::size_t n = area.apexes.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point a = area.apexes[i], b = area.apexes[j];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 == 0 ? 0 : std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
    if (std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy)) <= tol_mm) return true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < dx * (p.y - a.y) / dy + a.x) in = !in;
  }
  return in;
}

TEST_CASE("TrafficConfig reads its keys and rejects lengths that are not positive", "[unit][kernel][traffic]") {
  fais::Config config;
  CHECK(TrafficConfig::from(config).distance_per_cycle_mm == kDefaultDistanceMm);

  config.set("fais.traffic.distance-per-cycle", "30000");
  config.set("fais.traffic.agent-spacing", "6000");
  config.set("fais.traffic.lane-width", "3500");
  const TrafficConfig sut = TrafficConfig::from(config);

  CHECK(sut.distance_per_cycle_mm == 30'000);
  CHECK(sut.agent_spacing_mm == 6'000);
  CHECK(sut.lane_width_mm == 3'500);
  config.set("fais.traffic.lane-width", "0", "test.cfg");
  CHECK_THROWS_AS(TrafficConfig::from(config), fais::InputError);
  config.set("fais.traffic.lane-width", "wide", "test.cfg");
  CHECK_THROWS_AS(TrafficConfig::from(config), fais::InputError);
}

TEST_CASE("Traffic estimates a road's length, width and capacity from its outline", "[unit][kernel][traffic]") {
  const fais::Map chain = chain_map();
  const fais::Map bottleneck = bottleneck_map();
  const Traffic sut_chain(chain);
  const Traffic sut(bottleneck);

  const auto* middle = sut_chain.room(3);
  const auto* narrow = sut.room(kNarrow);
  const auto* dead_end = sut.room(kEast);

  REQUIRE(middle != nullptr);
  CHECK(middle->length_mm == Approx(10'000));
  CHECK(middle->width_mm == Approx(10'000));
  CHECK(middle->lanes_per_direction == 1);
  CHECK(middle->capacity_per_direction == 2);
  CHECK(fais::kernel::heading_name(*middle, Heading::kForward) == std::string("eastbound"));
  REQUIRE(narrow != nullptr);
  CHECK(narrow->width_mm == Approx(3'000));
  CHECK(narrow->capacity_per_direction == 2);
  REQUIRE(dead_end != nullptr);
  CHECK(dead_end->length_mm == Approx(std::hypot(40'000.0, 6'000.0)));
  CHECK(dead_end->capacity_per_direction == 8);
  CHECK(sut.room(99) == nullptr);
}

TEST_CASE("Traffic check_path names the reason for each invalid path", "[unit][kernel][traffic]") {
  const fais::Map map = chain_map();
  const Traffic sut(map);

  CHECK(sut.check_path(1, {1, 2, 3}, std::nullopt) == std::nullopt);
  CHECK(sut.check_path(1, {2, 3}, Point{25'000, 5'000}) == std::nullopt);
  CHECK(sut.check_path(1, {1, 1, 2}, std::nullopt) == std::nullopt);
  CHECK(sut.check_path(1, {}, std::nullopt) == std::nullopt);
  CHECK(sut.check_path(1, {}, Point{5'000, 5'000}) == "empty path with a destination");
  CHECK(sut.check_path(1, {3, 4}, std::nullopt) == "first area 3 is neither the current area 1 nor adjacent to it");
  CHECK(sut.check_path(1, {1, 2, 4}, std::nullopt) == "areas 2 and 4 are not adjacent");
  CHECK(sut.check_path(1, {1, 2, 99}, std::nullopt) == "unknown area 99 in the path");
  CHECK(sut.check_path(99, {1}, std::nullopt) == "current area 99 is unknown");
  CHECK(sut.check_path(1, {1, 2}, Point{25'000, 5'000}) == "destination (25000, 5000) is outside the last area 2");
}

TEST_CASE("Traffic rejects an invalid move and leaves the agent where it was", "[unit][kernel][traffic]") {
  const fais::Map map = chain_map();
  Traffic sut(map);
  std::vector<AgentPlacement> agents{{7, 1, {5'000, 5'000}, true}};

  const MoveOutcome out = sut.step(1, {{7, {1, 3}, std::nullopt}}, agents);

  REQUIRE(out.results.size() == 1);
  CHECK(out.results[0].cause == StopCause::kRejected);
  CHECK(out.results[0].reason == "areas 1 and 3 are not adjacent");
  CHECK(out.results[0].distance_mm == 0);
  CHECK(agents[0].area == 1);
  CHECK(agents[0].location == Point{5'000, 5'000});
}

TEST_CASE("Traffic moves an agent exactly the per-cycle distance along a straight chain", "[unit][kernel][traffic]") {
  const fais::Map map = chain_map();
  Traffic sut(map);
  std::vector<AgentPlacement> agents{{7, 1, {5'000, 5'000}, true}};
  const std::vector<EntityId> kPath{1, 2, 3, 4, 5, 6};
  const Point kAfterOneCycle{45'000, 5'000};  // 40 m east of road 1's centroid: road 5's centroid
  const Point kGoal{55'000, 5'000};

  const MoveOutcome first = sut.step(1, {{7, kPath, std::nullopt}}, agents);
  const MoveOutcome second = sut.step(2, {{7, {5, 6}, std::nullopt}}, agents);

  const auto& r1 = first.results.at(0);
  CHECK(r1.distance_mm == Approx(kDefaultDistanceMm));
  CHECK(r1.area == 5);
  CHECK(r1.location == kAfterOneCycle);
  CHECK_FALSE(r1.arrived);
  CHECK(r1.cause == StopCause::kNone);
  CHECK(r1.areas == std::vector<EntityId>{1, 2, 3, 4, 5});
  CHECK(r1.history == std::vector<Point>{{5'000, 5'000}, {10'000, 5'000}, {20'000, 5'000}, {30'000, 5'000},
                                         {40'000, 5'000}, kAfterOneCycle});
  const auto& r2 = second.results.at(0);
  CHECK(r2.distance_mm == Approx(10'000));
  CHECK(r2.arrived);
  CHECK(agents[0].area == 6);
  CHECK(agents[0].location == kGoal);
}

TEST_CASE("Traffic walks to a destination inside the last area", "[unit][kernel][traffic]") {
  const fais::Map map = chain_map();
  Traffic sut(map);
  std::vector<AgentPlacement> agents{{7, 1, {5'000, 5'000}, true}};
  const Point kDestination{12'000, 9'000};  // door (10, 5) m, then 2 m east and 4 m north

  const MoveOutcome out = sut.step(1, {{7, {1, 2}, kDestination}}, agents);

  CHECK(out.results.at(0).distance_mm == Approx(5'000 + std::hypot(2'000.0, 4'000.0)));
  CHECK(out.results.at(0).arrived);
  CHECK(agents[0].area == 2);
  CHECK(agents[0].location == kDestination);
}

// An L-shaped road 10 = [0, 20] x [0, 10] m plus [0, 10] x [10, 20] m between square roads 11
// (east, door (20, 5) m) and 12 (north, door (5, 20) m). The notch hides one door from the
// other; the centroid (8 333, 8 333) mm sees both.
fais::Map bend_map() {
  fais::Map map;
  map.roads.push_back(make_road(10, {{0, 0}, {20'000, 0}, {20'000, 10'000}, {10'000, 10'000}, {10'000, 20'000}, {0, 20'000}},
                                {kNoEntity, 11, kNoEntity, kNoEntity, 12, kNoEntity}, {8'333, 8'333}));
  map.roads.push_back(make_road(11, {{20'000, 0}, {30'000, 0}, {30'000, 10'000}, {20'000, 10'000}},
                                {kNoEntity, kNoEntity, kNoEntity, 10}, {25'000, 5'000}));
  map.roads.push_back(make_road(12, {{0, 20'000}, {10'000, 20'000}, {10'000, 30'000}, {0, 30'000}},
                                {10, kNoEntity, kNoEntity, kNoEntity}, {5'000, 25'000}));
  map.reindex();
  return map;
}

// A U-shaped road 20 = [0, 30] x [0, 10] m plus arms [0, 10] and [20, 30] x [10, 30] m, with
// square roads 21 on the right arm (door (25, 30) m) and 22 on the left arm (door (5, 30) m).
// Its centroid (15 000, 13 571) mm lies in the notch, so the walk goes round the inner corners
// (20, 10) and (10, 10) m.
fais::Map u_map() {
  fais::Map map;
  map.roads.push_back(make_road(20, {{0, 0}, {30'000, 0}, {30'000, 30'000}, {20'000, 30'000}, {20'000, 10'000},
                                     {10'000, 10'000}, {10'000, 30'000}, {0, 30'000}},
                                {kNoEntity, kNoEntity, 21, kNoEntity, kNoEntity, kNoEntity, 22, kNoEntity}, {15'000, 13'571}));
  map.roads.push_back(make_road(21, {{20'000, 30'000}, {30'000, 30'000}, {30'000, 40'000}, {20'000, 40'000}},
                                {20, kNoEntity, kNoEntity, kNoEntity}, {25'000, 35'000}));
  map.roads.push_back(make_road(22, {{0, 30'000}, {10'000, 30'000}, {10'000, 40'000}, {0, 40'000}},
                                {20, kNoEntity, kNoEntity, kNoEntity}, {5'000, 35'000}));
  map.reindex();
  return map;
}

TEST_CASE("Traffic walks by the centroid when the outline hides the next door", "[unit][kernel][traffic]") {
  const fais::Map map = bend_map();
  Traffic sut(map);
  std::vector<AgentPlacement> agents{{7, 11, {25'000, 5'000}, true}};
  const double kLegMm = std::hypot(11'667.0, 3'333.0);  // door -> centroid, centroid -> door

  const MoveOutcome out = sut.step(1, {{7, {11, 10, 12}, std::nullopt}}, agents);

  const auto& r = out.results.at(0);
  CHECK(r.history == std::vector<Point>{{25'000, 5'000}, {20'000, 5'000}, {8'333, 8'333}, {5'000, 20'000}, {5'000, 25'000}});
  CHECK(r.distance_mm == Approx(10'000 + 2 * kLegMm));
  CHECK(r.arrived);
  CHECK(agents[0].area == 12);
}

TEST_CASE("Traffic walks round inner corners when the outline hides the centroid too", "[unit][kernel][traffic]") {
  const fais::Map map = u_map();
  Traffic sut(map);
  std::vector<AgentPlacement> agents{{7, 21, {25'000, 35'000}, true}};
  const double kArmMm = std::hypot(5'000.0, 20'000.0);   // door (25, 30) -> corner (20, 10), and back up
  const double kLeft = kDefaultDistanceMm - 5'000 - kArmMm - 10'000;  // after the second corner
  const Point kEnd{static_cast<std::int32_t>(std::lround(10'000 - kLeft * 5'000 / kArmMm)),
                   static_cast<std::int32_t>(std::lround(10'000 + kLeft * 20'000 / kArmMm))};

  const MoveOutcome out = sut.step(1, {{7, {21, 20, 22}, std::nullopt}}, agents);

  const auto& r = out.results.at(0);
  CHECK(r.history == std::vector<Point>{{25'000, 35'000}, {25'000, 30'000}, {20'000, 10'000}, {10'000, 10'000}, kEnd});
  CHECK(r.distance_mm == Approx(kDefaultDistanceMm));
  CHECK(r.area == 20);
  CHECK(r.location == kEnd);
}

TEST_CASE("Traffic stops an agent at a closed road until the road opens", "[unit][kernel][traffic]") {
  const fais::Map map = chain_map();
  constexpr int kOpenAt = 3;
  Traffic sut(map, {}, {RoadClosure{3, kOpenAt}});
  std::vector<AgentPlacement> agents{{7, 1, {5'000, 5'000}, true}};
  const Point kWaiting{19'500, 5'000};  // 500 mm short of the door into road 3
  const auto move = [&agents] {
    return std::vector<MoveRequest>{{7, {agents[0].area, 2, 3, 4, 5}, std::nullopt}};
  };

  const MoveOutcome c1 = sut.step(1, move(), agents);
  const Point after_c1 = agents[0].location;
  const MoveOutcome c2 = sut.step(2, move(), agents);
  const Point after_c2 = agents[0].location;
  const MoveOutcome c3 = sut.step(kOpenAt, move(), agents);

  CHECK(sut.closed(3, kOpenAt - 1));
  CHECK_FALSE(sut.closed(3, kOpenAt));
  CHECK_FALSE(sut.closed(2, 1));
  CHECK(sut.closed_roads(0) == std::vector<EntityId>{3});
  CHECK(c1.results[0].cause == StopCause::kClosed);
  CHECK(c1.results[0].blocking_road == 3);
  CHECK(c1.results[0].reason == "road 3 closed");
  CHECK(c1.results[0].distance_mm == Approx(14'500));
  CHECK(after_c1 == kWaiting);
  CHECK(c2.results[0].cause == StopCause::kClosed);
  CHECK(c2.results[0].distance_mm == 0);
  CHECK(after_c2 == kWaiting);
  CHECK(c3.results[0].cause == StopCause::kNone);
  CHECK(c3.results[0].arrived);
  CHECK(c3.results[0].distance_mm == Approx(25'500));
  CHECK(agents[0].area == 5);
}

TEST_CASE("Traffic rejects a closure of an id that is not a road", "[unit][kernel][traffic]") {
  const fais::Map map = chain_map();
  CHECK_THROWS_AS(Traffic(map, {}, {RoadClosure{99, 5}}), fais::InputError);
}

TEST_CASE("Agents standing on a road take room in their direction whether they move or not", "[unit][kernel][traffic]") {
  const fais::Map map = bottleneck_map();
  Traffic sut(map);
  // Three parked agents with no known direction alternate: eastbound, westbound, eastbound.
  std::vector<AgentPlacement> agents{{10, kNarrow, kNarrowCentre, false},
                                     {11, kNarrow, kNarrowCentre, false},
                                     {12, kNarrow, kNarrowCentre, false},
                                     {1, kWest, kWestCentre, true},
                                     {2, kEast, kEastCentre, true}};

  const MoveOutcome out = sut.step(1, {{1, {kWest, kNarrow}, std::nullopt}, {2, {kEast, kNarrow}, std::nullopt},
                                       {10, {kNarrow, kEast}, std::nullopt}},
                                   agents);

  CHECK(out.find(1)->cause == StopCause::kFull);
  CHECK(out.find(1)->reason == "road 2 full (2/2 eastbound)");
  CHECK(out.find(1)->location == Point{19'500, 6'000});
  CHECK(out.find(2)->cause == StopCause::kNone);
  CHECK(out.find(2)->area == kNarrow);
  CHECK(out.find(10)->cause == StopCause::kImmobile);
  CHECK(out.find(10)->area == kNarrow);
  CHECK(sut.occupancy(kNarrow, Heading::kForward) == 2);
  CHECK(sut.occupancy(kNarrow, Heading::kBackward) == 2);
}

TEST_CASE("Traffic lets a lower id use room freed later in the same cycle", "[unit][kernel][traffic]") {
  const fais::Map map = bottleneck_map();
  Traffic sut(map);
  std::vector<AgentPlacement> agents{{10, kNarrow, kNarrowCentre, true},
                                     {11, kNarrow, kNarrowCentre, true},
                                     {1, kWest, kWestCentre, true}};
  const std::vector<MoveRequest> moves{{1, eastward_from(kWest), std::nullopt},
                                       {10, eastward_from(kNarrow), std::nullopt},
                                       {11, eastward_from(kNarrow), std::nullopt}};

  const MoveOutcome out = sut.step(1, moves, agents);

  // Agent 1 is refused first (10 and 11 face east), retried once they have left, and walks
  // 10 m to the door, 10 m across the narrow road and 20 m to the east road's centroid.
  CHECK(out.find(1)->cause == StopCause::kNone);
  CHECK(out.find(1)->areas == std::vector<EntityId>{kWest, kNarrow, kEast});
  CHECK(out.find(1)->distance_mm == Approx(kDefaultDistanceMm));
  CHECK(out.find(1)->location == kEastCentre);
}

struct QueueRun {
  std::vector<std::vector<AgentPlacement>> cycles;  ///< placements after each cycle, by agent id
  std::vector<MoveOutcome> outcomes;
};

/// Six agents from the west road's centroid through the narrow road, 10 m per cycle.
QueueRun run_queue(bool reversed_input) {
  const fais::Map map = bottleneck_map();
  TrafficConfig config;
  config.distance_per_cycle_mm = 10'000;
  Traffic sut(map, config);
  std::vector<AgentPlacement> agents;
  for (EntityId id = 1; id <= 6; ++id) agents.push_back({id, kWest, kWestCentre, true});
  if (reversed_input) std::reverse(agents.begin(), agents.end());
  QueueRun run;
  for (int cycle = 1; cycle <= 8; ++cycle) {
    std::vector<MoveRequest> moves;
    for (const AgentPlacement& a : agents) moves.push_back({a.agent, eastward_from(a.area), std::nullopt});
    if (reversed_input) std::reverse(moves.begin(), moves.end());
    run.outcomes.push_back(sut.step(cycle, moves, agents));
    auto sorted = agents;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.agent < b.agent; });
    run.cycles.push_back(sorted);
  }
  return run;
}

TEST_CASE("A narrow road of capacity 2 holds two agents at a time and the rest queue in order", "[unit][kernel][traffic]") {
  constexpr int kCapacity = 2;
  const Point kWaiting{19'500, 6'000};

  const QueueRun sut = run_queue(false);

  std::vector<EntityId> entered, arrived;
  for (std::size_t c = 0; c < sut.cycles.size(); ++c) {
    const auto& placed = sut.cycles[c];
    CHECK(std::count_if(placed.begin(), placed.end(), [](const auto& a) { return a.area == kNarrow; }) <= kCapacity);
    for (const auto& r : sut.outcomes[c].results) {  // in ascending id, the order the model moves them
      if (std::find(r.areas.begin() + 1, r.areas.end(), kNarrow) != r.areas.end()) entered.push_back(r.agent);
      if (std::find(r.areas.begin() + 1, r.areas.end(), kEast) != r.areas.end()) arrived.push_back(r.agent);
      if (r.cause == StopCause::kFull) {
        CHECK(r.area == kWest);
        CHECK(r.reason == "road 2 full (2/2 eastbound)");
      }
    }
  }
  // By hand: 1, 2 reach the door with the cycle's last metre and cross it; 3..6 are refused and
  // wait 500 mm short. Next cycle 1, 2 leave first, so 3, 4 enter, and so on in pairs.
  const auto& first = sut.cycles[0];
  CHECK(first[0].area == kNarrow);
  CHECK(first[0].location == Point{20'000, 6'000});
  CHECK(first[1].area == kNarrow);
  for (std::size_t i = 2; i < 6; ++i) {
    CHECK(first[i].area == kWest);
    CHECK(first[i].location == kWaiting);
  }
  CHECK(sut.cycles[1][2].location == Point{29'500, 6'000});
  CHECK(entered == std::vector<EntityId>{1, 2, 3, 4, 5, 6});
  CHECK(arrived == entered);
  for (const auto& a : sut.cycles.back()) {
    CHECK(a.area == kEast);
    CHECK(a.location == kEastCentre);
  }
}

TEST_CASE("Traffic gives the same result whatever the order of its input", "[unit][kernel][traffic]") {
  const QueueRun a = run_queue(false);

  const QueueRun sut = run_queue(true);

  REQUIRE(sut.cycles.size() == a.cycles.size());
  for (std::size_t c = 0; c < a.cycles.size(); ++c) {
    for (std::size_t i = 0; i < a.cycles[c].size(); ++i) {
      CHECK(sut.cycles[c][i].area == a.cycles[c][i].area);
      CHECK(sut.cycles[c][i].location == a.cycles[c][i].location);
    }
    REQUIRE(sut.outcomes[c].results.size() == a.outcomes[c].results.size());
    for (std::size_t i = 0; i < a.outcomes[c].results.size(); ++i) {
      CHECK(sut.outcomes[c].results[i].agent == a.outcomes[c].results[i].agent);
      CHECK(sut.outcomes[c].results[i].distance_mm == a.outcomes[c].results[i].distance_mm);
      CHECK(sut.outcomes[c].results[i].history == a.outcomes[c].results[i].history);
      CHECK(sut.outcomes[c].results[i].reason == a.outcomes[c].results[i].reason);
    }
  }
}

TEST_CASE("Moves along BFS paths on sakae keep to the per-cycle distance and end inside legal areas", "[unit][kernel][traffic]") {
  const fais::World world = fais::gis::load_map_folder(std::filesystem::path(FAIS_SOURCE_DIR) / "maps/sakae");
  const fais::Map& map = world.map;
  const fais::RoadGraph graph(map);
  constexpr std::size_t kAgents = 40;
  constexpr int kCycles = 25;
  const double kCapMm = kDefaultDistanceMm + 1e-6;
  std::vector<RoadClosure> closures;
  for (std::size_t i = 0; i < map.roads.size(); i += 97) closures.push_back({map.roads[i].id, 10});
  Traffic sut(map, {}, closures);
  std::vector<AgentPlacement> agents;
  std::vector<EntityId> goals;
  for (std::size_t i = 0; i < kAgents; ++i) {
    const fais::Road& start = map.roads[(i * 29) % map.roads.size()];
    agents.push_back({static_cast<EntityId>(1'000'000 + i), start.id, start.centroid, true});
    // A third share one goal so that they jam on the roads near it.
    goals.push_back(map.roads[i < kAgents / 3 ? 400 : (i * 53 + 400) % map.roads.size()].id);
  }

  std::size_t crossings = 0, full = 0, closed = 0;
  for (int cycle = 1; cycle <= kCycles; ++cycle) {
    std::vector<MoveRequest> moves;
    std::vector<std::vector<EntityId>> planned(kAgents);
    for (std::size_t i = 0; i < kAgents; ++i) {
      if (auto p = graph.bfs_path(agents[i].area, goals[i])) planned[i] = p->areas;
      if (!planned[i].empty()) moves.push_back({agents[i].agent, planned[i], std::nullopt});
    }
    const MoveOutcome out = sut.step(cycle, moves, agents);
    for (std::size_t i = 0; i < kAgents; ++i) {
      const auto* r = out.find(agents[i].agent);
      if (r == nullptr) continue;
      REQUIRE(r->cause != StopCause::kRejected);
      CHECK(r->distance_mm <= kCapMm);
      CHECK(std::find(planned[i].begin(), planned[i].end(), r->area) != planned[i].end());
      const fais::Area* area = map.area(r->area);
      REQUIRE(area != nullptr);
      INFO("cycle " << cycle << ": agent " << r->agent << " in " << r->area << " at " << r->location.x << ", " << r->location.y);
      CHECK(inside(*area, r->location, 1.0));
      double walked = 0;
      for (std::size_t k = 1; k < r->history.size(); ++k) walked += fais::distance_mm(r->history[k - 1], r->history[k]);
      CHECK(walked == Approx(r->distance_mm).margin(2.0 * r->history.size()));
      for (std::size_t k = 1; k < r->areas.size(); ++k) {
        CHECK(graph.arc_between(r->areas[k - 1], r->areas[k]).has_value());
        CHECK_FALSE(sut.closed(r->areas[k], cycle));
      }
      crossings += r->areas.size() - 1;
      full += r->cause == StopCause::kFull ? 1 : 0;
      closed += r->cause == StopCause::kClosed ? 1 : 0;
    }
  }
  CHECK(crossings > kAgents);  // they did get somewhere
  CHECK(full > 0);
  CHECK(closed > 0);
}

}  // namespace
