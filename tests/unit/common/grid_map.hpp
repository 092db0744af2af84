#pragma once
// The hand-built 3 x 3 grid of 10 m roads with a building, whose paths and lengths are worked out
// by hand (drawn in test_road_graph.cpp): the road graph's and the brigade's path-planning tests.

#include <cmath>
#include <vector>

#include "fais/core/world.hpp"

namespace fais_test::grid {

using fais::AreaEdge;
using fais::EntityId;
using fais::kNoEntity;
using fais::Point;

constexpr std::int32_t kCell = 10'000;  // mm
constexpr EntityId kBuilding = 200;
constexpr double kRoadArcMm = 10'000.0;
inline const double kDoorArcMm = 5'000.0 + 5'000.0 * std::sqrt(5.0);

constexpr EntityId road_id(int column, int row) { return 100 + 3 * row + column; }

/// Sets apexes and edges from an outline and the neighbour of each side.
template <typename AreaT>
inline AreaT make_area(EntityId id, std::vector<Point> outline, std::vector<EntityId> neighbours, Point centre) {
  AreaT a;
  a.id = id;
  a.apexes = outline;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    a.edges.push_back(AreaEdge{outline[i], outline[(i + 1) % outline.size()], neighbours[i]});
  }
  a.centroid = centre;
  return a;
}

inline fais::Map grid_map() {
  fais::Map map;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const std::int32_t x0 = col * kCell, y0 = row * kCell, x1 = x0 + kCell, y1 = y0 + kCell;
      const EntityId below = row > 0 ? road_id(col, row - 1) : kNoEntity;
      EntityId right = col < 2 ? road_id(col + 1, row) : kNoEntity;
      if (col == 2 && row == 0) right = kBuilding;
      const EntityId above = row < 2 ? road_id(col, row + 1) : kNoEntity;
      const EntityId left = col > 0 ? road_id(col - 1, row) : kNoEntity;
      map.roads.push_back(make_area<fais::Road>(road_id(col, row), {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}},
                                                {below, right, above, left}, {x0 + kCell / 2, y0 + kCell / 2}));
    }
  }
  map.buildings.push_back(make_area<fais::Building>(
      kBuilding, {{30'000, 0}, {50'000, 0}, {50'000, 20'000}, {30'000, 20'000}, {30'000, 10'000}},
      {kNoEntity, kNoEntity, kNoEntity, kNoEntity, road_id(2, 0)}, {40'000, 10'000}));
  map.reindex();
  return map;
}

/// The grid as a world for a brigade `me` standing on road 100: building 200 the refuge, road
/// 108 a hydrant; `station` (kNoEntity: none) a fire station in building 200.
inline fais::World grid_world(EntityId me, EntityId station = kNoEntity) {
  fais::World w;
  w.map = grid_map();
  w.scenario.refuges.push_back(fais::Refuge{kBuilding});
  w.scenario.hydrants.push_back(108);
  if (station != kNoEntity) w.scenario.agents.push_back({station, fais::AgentKind::kFireStation, kBuilding});  // a station it hears
  w.scenario.agents.push_back({me, fais::AgentKind::kFireBrigade, 100});
  return w;
}

}  // namespace fais_test::grid
