#pragma once
// Field-by-field comparison of two worlds, for tests: every difference, named by entity and
// field ("building 953: floors 2 != 3"), so a failing test says exactly what travelled wrong.

#include <sstream>
#include <string>
#include <vector>

#include "fais/core/world.hpp"

namespace fais_test {

class WorldDiff {
public:
  /// Every difference of `got` from `expected`; empty when equal in every field.
  static std::vector<std::string> of(const fais::World& expected, const fais::World& got) {
    WorldDiff d;
    d.field("map", "name", expected.map.name, got.map.name);
    d.field("map", "gml_node_count", expected.map.gml_node_count, got.map.gml_node_count);
    d.field("map", "gml_edge_count", expected.map.gml_edge_count, got.map.gml_edge_count);
    d.field("map", "max_id", expected.map.max_id, got.map.max_id);
    d.point("map", "extent", expected.map.extent, got.map.extent);
    d.field("world", "seed", expected.seed, got.seed);
    d.field("map", "building count", expected.map.buildings.size(), got.map.buildings.size());
    d.field("map", "road count", expected.map.roads.size(), got.map.roads.size());
    for (const fais::Building& e : expected.map.buildings) {
      const std::string who = "building " + std::to_string(e.id);
      const fais::Building* g = got.map.building(e.id);
      if (g == nullptr) {
        d.out_.push_back(who + ": missing");
        continue;
      }
      d.area(who, e, *g);
      d.field(who, "floors", e.floors, g->floors);
      d.field(who, "material", static_cast<int>(e.material), static_cast<int>(g->material));
      d.field(who, "importance", e.importance, g->importance);
      d.field(who, "ground_area_m2", e.ground_area_m2, g->ground_area_m2);
      d.field(who, "use", static_cast<int>(e.use), static_cast<int>(g->use));
      d.field(who, "entrances", join(e.entrances()), join(g->entrances()));
    }
    for (const fais::Road& e : expected.map.roads) {
      const std::string who = "road " + std::to_string(e.id);
      const fais::Road* g = got.map.road(e.id);
      if (g == nullptr) {
        d.out_.push_back(who + ": missing");
        continue;
      }
      d.area(who, e, *g);
      d.field(who, "hydrant", e.hydrant, g->hydrant);
    }
    const fais::Scenario& es = expected.scenario;
    const fais::Scenario& gs = got.scenario;
    d.field("scenario", "agent count", es.agents.size(), gs.agents.size());
    for (std::size_t i = 0; i < std::min(es.agents.size(), gs.agents.size()); ++i) {
      const std::string who = "scenario agent #" + std::to_string(i);
      d.field(who, "id", es.agents[i].id, gs.agents[i].id);
      d.field(who, "kind", static_cast<int>(es.agents[i].kind), static_cast<int>(gs.agents[i].kind));
      d.field(who, "location", es.agents[i].location, gs.agents[i].location);
    }
    d.field("scenario", "fires", join(es.fires), join(gs.fires));
    d.field("scenario", "hydrants", join(es.hydrants), join(gs.hydrants));
    d.field("scenario", "gas_stations", join(es.gas_stations), join(gs.gas_stations));
    d.field("scenario", "refuge count", es.refuges.size(), gs.refuges.size());
    for (std::size_t i = 0; i < std::min(es.refuges.size(), gs.refuges.size()); ++i) {
      const std::string who = "scenario refuge #" + std::to_string(i);
      d.field(who, "building", es.refuges[i].building, gs.refuges[i].building);
      d.field(who, "bed_capacity", es.refuges[i].bed_capacity, gs.refuges[i].bed_capacity);
      d.field(who, "refill_capacity", es.refuges[i].refill_capacity, gs.refuges[i].refill_capacity);
    }
    d.field("scenario", "ignored kinds", es.ignored.size(), gs.ignored.size());
    for (const auto& [element, count] : es.ignored) {
      auto it = gs.ignored.find(element);
      d.field("scenario ignored " + element, "count", count, it == gs.ignored.end() ? -1 : it->second);
    }
    d.field("scenario", "fire_station_added", es.fire_station_added, gs.fire_station_added);
    return d.out_;
  }

private:
  template <class T>
  void field(const std::string& who, const char* name, const T& e, const T& g) {
    if (e == g) return;
    std::ostringstream s;
    s << who << ": " << name << " " << g << " != expected " << e;
    out_.push_back(s.str());
  }
  void point(const std::string& who, const std::string& name, fais::Point e, fais::Point g) {
    field(who, (name + ".x").c_str(), e.x, g.x);
    field(who, (name + ".y").c_str(), e.y, g.y);
  }
  void area(const std::string& who, const fais::Area& e, const fais::Area& g) {
    point(who, "centroid", e.centroid, g.centroid);
    field(who, "area_m2", e.area_m2, g.area_m2);  // exact: doubles travel bit for bit in CDR
    field(who, "apex count", e.apexes.size(), g.apexes.size());
    for (std::size_t i = 0; i < std::min(e.apexes.size(), g.apexes.size()); ++i) {
      point(who, "apex " + std::to_string(i), e.apexes[i], g.apexes[i]);
    }
    field(who, "edge count", e.edges.size(), g.edges.size());
    for (std::size_t i = 0; i < std::min(e.edges.size(), g.edges.size()); ++i) {
      const std::string edge = "edge " + std::to_string(i);
      point(who, edge + " start", e.edges[i].start, g.edges[i].start);
      point(who, edge + " end", e.edges[i].end, g.edges[i].end);
      field(who, (edge + " neighbour").c_str(), e.edges[i].neighbour, g.edges[i].neighbour);
    }
  }
  template <class V>
  static std::string join(const V& values) {
    std::ostringstream s;
    for (const auto& v : values) s << v << ' ';
    return s.str();
  }

  std::vector<std::string> out_;
};

}  // namespace fais_test
