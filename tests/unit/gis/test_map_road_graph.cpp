// fais::RoadGraph on the bundled maps, against a graph the test builds from its own GML scan
// (gml_scan.hpp): areas in ascending id order, each passable side in file order an arc to its
// rcr:neighbour, lengths from centroids and door midpoints computed here in double. BFS here
// explores arcs in that order, which is RoadGraph's documented tie-break (lower arc index).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <queue>

#include "bundled_maps.hpp"
#include "fais/core/road_graph.hpp"

namespace {

using fais::EntityId;
using fais::RoadGraph;
using fais_test::bundled_world;
using fais_test::kBundledMaps;

// A centroid and a door midpoint are each rounded to the mm grid (at most 0.71 mm off), so an arc
// of two legs may be up to 4 x 0.71 mm off the exact walk.
constexpr double kArcToleranceMm = 3.0;

struct ScannedGraph {
  struct Arc {
    std::size_t to;
    double length_mm;
  };
  std::vector<long> ids;  // ascending
  std::vector<bool> building;
  std::map<long, std::size_t> index;
  std::vector<std::vector<Arc>> arcs;  // per area, its passable sides in file order

  std::size_t arc_count() const {
    std::size_t n = 0;
    for (const auto& a : arcs) n += a.size();
    return n;
  }
};

ScannedGraph scanned_graph(const std::string& map) {
  const fais_test::ScannedGml& gml = fais_test::scanned_gml(map);
  std::vector<const fais_test::ScannedArea*> areas;
  for (const auto& a : gml.areas) areas.push_back(&a);
  std::sort(areas.begin(), areas.end(), [](auto* a, auto* b) { return a->id < b->id; });
  ScannedGraph g;
  std::vector<fais_test::AreaAndCentroid> centre;
  for (const fais_test::ScannedArea* a : areas) {
    g.index[a->id] = g.ids.size();
    g.ids.push_back(a->id);
    g.building.push_back(a->building);
    centre.push_back(fais_test::shoelace(fais_test::outline_m(gml, *a)));
  }
  g.arcs.resize(areas.size());
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const auto outline = fais_test::outline_m(gml, *areas[i]);
    for (std::size_t s = 0; s < outline.size(); ++s) {
      const long nb = areas[i]->sides[s].neighbour;
      if (nb < 0) continue;
      const std::size_t j = g.index.at(nb);
      const auto& [ax, ay] = outline[s];
      const auto& [bx, by] = outline[(s + 1) % outline.size()];
      const double dx = (ax + bx) / 2, dy = (ay + by) / 2;
      const double metres = std::hypot(centre[i].cx_m - dx, centre[i].cy_m - dy) +
                            std::hypot(dx - centre[j].cx_m, dy - centre[j].cy_m);
      g.arcs[i].push_back({j, metres * 1000.0});
    }
  }
  return g;
}

/// Breadth-first search from `from`: hops to every area (-1 unreachable) and each one's parent.
struct Bfs {
  std::vector<int> hops;
  std::vector<std::size_t> parent;
};
Bfs bfs(const ScannedGraph& g, std::size_t from) {
  Bfs out{std::vector<int>(g.ids.size(), -1), std::vector<std::size_t>(g.ids.size(), from)};
  std::deque<std::size_t> queue{from};
  out.hops[from] = 0;
  while (!queue.empty()) {
    const std::size_t n = queue.front();
    queue.pop_front();
    for (const auto& arc : g.arcs[n]) {
      if (out.hops[arc.to] >= 0) continue;
      out.hops[arc.to] = out.hops[n] + 1;
      out.parent[arc.to] = n;
      queue.push_back(arc.to);
    }
  }
  return out;
}

std::vector<EntityId> path_to(const ScannedGraph& g, const Bfs& b, std::size_t from, std::size_t to) {
  std::vector<EntityId> out;
  for (std::size_t n = to;; n = b.parent[n]) {
    out.push_back(static_cast<EntityId>(g.ids[n]));
    if (n == from) break;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

/// Length of a shortest path and its number of arcs.
std::pair<double, std::size_t> dijkstra_mm(const ScannedGraph& g, std::size_t from, std::size_t to) {
  std::vector<double> dist(g.ids.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> hops(g.ids.size(), 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[from] = 0;
  open.push({0, from});
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    for (const auto& arc : g.arcs[n]) {
      if (d + arc.length_mm < dist[arc.to]) {
        dist[arc.to] = d + arc.length_mm;
        hops[arc.to] = hops[n] + 1;
        open.push({dist[arc.to], arc.to});
      }
    }
  }
  return {dist[to], hops[to]};
}

/// Weakly connected components of the scanned graph, by union-find over arcs.
int component_count(const ScannedGraph& g) {
  std::vector<std::size_t> up(g.ids.size());
  std::iota(up.begin(), up.end(), 0);
  auto root = [&](std::size_t n) {
    while (up[n] != n) n = up[n];
    return n;
  };
  for (std::size_t n = 0; n < g.arcs.size(); ++n) {
    for (const auto& arc : g.arcs[n]) up[root(n)] = root(arc.to);
  }
  int count = 0;
  for (std::size_t n = 0; n < up.size(); ++n) count += up[n] == n;
  return count;
}

TEST_CASE("RoadGraph of every bundled map has a node per area and an arc per passable side",
          "[unit][gis][road_graph]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const ScannedGraph expected = scanned_graph(m.name);

    const RoadGraph sut(bundled_world(m.name).map);

    REQUIRE(sut.node_count() == m.buildings + m.roads);
    REQUIRE(sut.node_count() == expected.ids.size());
    REQUIRE(sut.arc_count() == expected.arc_count());
    REQUIRE(sut.arc_count() == fais_test::scanned_gml(m.name).passable_sides());
    for (std::size_t i = 0; i < expected.ids.size(); ++i) {
      INFO("area " << expected.ids[i]);
      const RoadGraph::Node n = *sut.node_of(static_cast<EntityId>(expected.ids[i]));
      REQUIRE(sut.is_building(n) == expected.building[i]);
      const auto [first, last] = sut.arcs_of(n);
      REQUIRE(last - first == expected.arcs[i].size());
      for (const auto& arc : expected.arcs[i]) {
        REQUIRE(sut.arc_between(static_cast<EntityId>(expected.ids[i]), static_cast<EntityId>(expected.ids[arc.to])));
      }
    }
  }
}

TEST_CASE("RoadGraph arc lengths on every bundled map match walks through the door computed here",
          "[unit][gis][road_graph]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const ScannedGraph expected = scanned_graph(m.name);

    const RoadGraph sut(bundled_world(m.name).map);

    for (std::size_t i = 0; i < expected.ids.size(); ++i) {
      const auto [first, last] = sut.arcs_of(*sut.node_of(static_cast<EntityId>(expected.ids[i])));
      for (RoadGraph::ArcIndex a = first; a < last; ++a) {
        INFO("area " << expected.ids[i] << ", arc " << a - first);
        const auto& want = expected.arcs[i][a - first];
        REQUIRE(sut.id_of(sut.arc(a).to) == expected.ids[want.to]);
        REQUIRE(std::abs(sut.arc(a).length_mm - want.length_mm) <= kArcToleranceMm);
      }
    }
  }
}

TEST_CASE("RoadGraph of every bundled map is one connected component", "[unit][gis][road_graph]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const ScannedGraph expected = scanned_graph(m.name);
    REQUIRE(component_count(expected) == 1);

    const RoadGraph sut(bundled_world(m.name).map);
    const RoadGraph::Components components = sut.components();

    REQUIRE(components.count == 1);
    REQUIRE(std::all_of(components.of_node.begin(), components.of_node.end(), [](int c) { return c == 0; }));
    REQUIRE(fais::gis::summarise(bundled_world(m.name)).graph_components == 1);
  }
}

TEST_CASE("RoadGraph bfs_hops on every bundled map agrees with an independent BFS from the first brigade",
          "[unit][gis][road_graph]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais::World& world = bundled_world(m.name);
    const EntityId start = world.scenario.agents.at(1).location;  // agents[0] is the fire station
    const ScannedGraph g = scanned_graph(m.name);
    const Bfs expected = bfs(g, g.index.at(start));

    const RoadGraph sut(world.map);
    const std::vector<int> hops = sut.bfs_hops(start);

    for (std::size_t i = 0; i < g.ids.size(); ++i) {
      INFO("area " << g.ids[i]);
      REQUIRE(hops[*sut.node_of(static_cast<EntityId>(g.ids[i]))] == expected.hops[i]);
    }
  }
}

/// The last node of a graph: a target somewhere in the map.
RoadGraph::Node targets_of_map_end(const RoadGraph& graph) { return static_cast<RoadGraph::Node>(graph.node_count() - 1); }

TEST_CASE("RoadGraph bfs_reach_until answers at its targets as bfs_reach does, and searches no farther",
          "[unit][gis][road_graph]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais::World& world = bundled_world(m.name);
    const RoadGraph sut(world.map);
    const EntityId start = world.scenario.agents.at(1).location;
    // Closed arcs, as a station's road knowledge has them: every seventh.
    RoadGraph::ArcMask closed(sut.arc_count(), false);
    for (std::size_t i = 0; i < closed.size(); i += 7) closed[i] = true;
    for (const RoadGraph::ArcMask& blocked : {RoadGraph::ArcMask{}, closed}) {
      const RoadGraph::Reach whole = sut.bfs_reach(start, blocked);
      // Targets: the scenario's fires and every 97th building, listed twice over.
      std::vector<RoadGraph::Node> targets;
      for (const EntityId fire : world.scenario.fires) targets.push_back(*sut.node_of(fire));
      for (std::size_t i = 0; i < world.map.buildings.size(); i += 97) targets.push_back(*sut.node_of(world.map.buildings[i].id));
      targets.insert(targets.end(), targets.begin(), targets.end());
      const RoadGraph::Reach until = sut.bfs_reach_until(start, targets, blocked);
      for (const RoadGraph::Node t : targets) {
        INFO("target " << sut.id_of(t));
        REQUIRE(until.hops[t] == whole.hops[t]);
        REQUIRE(until.metres[t] == whole.metres[t]);
      }
      // It stopped at the farthest target: nothing beyond it was searched. A target it cannot
      // reach leaves it searching all it can reach, as bfs_reach does.
      int farthest = 0;
      bool all_reached = true;
      for (const RoadGraph::Node t : targets) {
        farthest = std::max(farthest, whole.hops[t]);
        all_reached = all_reached && whole.hops[t] >= 0;
      }
      for (std::size_t n = 0; n < whole.hops.size(); ++n) {
        if (!all_reached) {
          REQUIRE(until.hops[n] == whole.hops[n]);
        } else if (whole.hops[n] > farthest) {
          REQUIRE(until.hops[n] == -1);
        }
      }
    }
    // The start its only target: met at once, nothing else searched.
    const RoadGraph::Node here = *sut.node_of(start);
    const RoadGraph::Reach one = sut.bfs_reach_until(start, std::vector<RoadGraph::Node>{here});
    REQUIRE(std::count_if(one.hops.begin(), one.hops.end(), [](int h) { return h >= 0; }) == 1);
    REQUIRE(one.hops[here] == 0);
    REQUIRE(one.metres[here] == 0);
    REQUIRE(sut.bfs_reach_until(start, {}).hops[here] == -1);  // no targets: no search
    // A target outside the graph is ignored: with another it is as if alone.
    const RoadGraph::Node far = targets_of_map_end(sut);
    const std::vector<RoadGraph::Node> with_stray = {far, static_cast<RoadGraph::Node>(sut.node_count() + 5)};
    REQUIRE(sut.bfs_reach_until(start, with_stray).hops == sut.bfs_reach_until(start, std::vector<RoadGraph::Node>{far}).hops);
  }
}

/// The test map's brigade start, fire and refuge (scenario.xml), and the area farthest in hops
/// from the brigade (lowest id among the farthest), found by the independent BFS.
struct TestMapPlaces {
  static constexpr EntityId kBrigade = 256;
  static constexpr EntityId kFire = 248;
  static constexpr EntityId kRefuge = 255;
  ScannedGraph graph = scanned_graph("test");
  Bfs from_brigade = bfs(graph, graph.index.at(kBrigade));
  EntityId farthest() const {
    const auto it = std::max_element(from_brigade.hops.begin(), from_brigade.hops.end());
    return static_cast<EntityId>(graph.ids[static_cast<std::size_t>(it - from_brigade.hops.begin())]);
  }
};

TEST_CASE("RoadGraph BFS paths on the test map are the independent BFS's paths", "[unit][gis][road_graph]") {
  const TestMapPlaces places;
  const std::size_t from = places.graph.index.at(TestMapPlaces::kBrigade);
  const EntityId far = places.farthest();
  REQUIRE(places.from_brigade.hops[places.graph.index.at(far)] > 10);  // a long way, to test something
  const RoadGraph sut(bundled_world("test").map);

  for (const EntityId to : {TestMapPlaces::kFire, TestMapPlaces::kRefuge, far}) {
    INFO("to " << to);
    const auto expected = path_to(places.graph, places.from_brigade, from, places.graph.index.at(to));

    const auto path = sut.bfs_path(TestMapPlaces::kBrigade, to);

    REQUIRE(path.has_value());
    REQUIRE(path->areas == expected);
    double length = 0;
    for (std::size_t i = 0; i + 1 < path->areas.size(); ++i) {
      length += sut.arc(*sut.arc_between(path->areas[i], path->areas[i + 1])).length_mm;
    }
    REQUIRE(path->length_mm == Approx(length));
  }
}

TEST_CASE("RoadGraph shortest paths on the test map have an independent Dijkstra's length",
          "[unit][gis][road_graph]") {
  const TestMapPlaces places;
  const EntityId far = places.farthest();
  const RoadGraph sut(bundled_world("test").map);

  for (const auto& [from, to] : {std::pair{TestMapPlaces::kBrigade, TestMapPlaces::kFire},
                                 std::pair{TestMapPlaces::kRefuge, TestMapPlaces::kFire},
                                 std::pair{TestMapPlaces::kBrigade, far}}) {
    INFO(from << " to " << to);
    const auto [expected, expected_hops] =
        dijkstra_mm(places.graph, places.graph.index.at(from), places.graph.index.at(to));

    const auto path = sut.shortest_path(from, to);

    REQUIRE(path.has_value());
    REQUIRE(path->areas.front() == from);
    REQUIRE(path->areas.back() == to);
    double length = 0;
    for (std::size_t i = 0; i + 1 < path->areas.size(); ++i) {
      const auto arc = sut.arc_between(path->areas[i], path->areas[i + 1]);
      REQUIRE(arc.has_value());
      length += sut.arc(*arc).length_mm;
    }
    REQUIRE(path->length_mm == Approx(length));
    // Each side's optimum is at most the other's path, whose arcs are each within the tolerance.
    const double hops = static_cast<double>(std::max(path->areas.size() - 1, expected_hops));
    REQUIRE(std::abs(path->length_mm - expected) <= kArcToleranceMm * hops);
    REQUIRE(path->length_mm <= sut.bfs_path(from, to)->length_mm + 1e-6);
  }
}

}  // namespace
