#pragma once
// A hand-made street for the station's tests: five 10 m roads in a row (100-104, x 0-50 m,
// y 0-10 m) and above each a 10 m building (200-204, y 10-20 m) whose door opens on the road
// below it. Building centroids are 10 m apart on y = 15 m (x = 5, 15, 25, 35, 45 m); road arcs
// are 10 m, a door arc 5 + 5 = 10 m.
//
//   200 201 202 203 204
//   100-101-102-103-104

#include "../common/grid_map.hpp"

namespace fais_test::street {

inline fais::EntityId road(int i) { return 100 + i; }
inline fais::EntityId building(int i) { return 200 + i; }

inline fais::World street_world() {
  using fais_test::grid::make_area;
  fais::World w;
  constexpr std::int32_t kCell = 10'000;
  for (int i = 0; i < 5; ++i) {
    const std::int32_t x0 = i * kCell, x1 = x0 + kCell;
    const fais::EntityId left = i > 0 ? road(i - 1) : fais::kNoEntity;
    const fais::EntityId right = i < 4 ? road(i + 1) : fais::kNoEntity;
    w.map.roads.push_back(make_area<fais::Road>(road(i), {{x0, 0}, {x1, 0}, {x1, kCell}, {x0, kCell}},
                                                {fais::kNoEntity, right, building(i), left}, {x0 + kCell / 2, kCell / 2}));
    auto b = make_area<fais::Building>(building(i), {{x0, kCell}, {x1, kCell}, {x1, 2 * kCell}, {x0, 2 * kCell}},
                                       {road(i), fais::kNoEntity, fais::kNoEntity, fais::kNoEntity}, {x0 + kCell / 2, kCell + kCell / 2});
    b.ground_area_m2 = 100;
    w.map.buildings.push_back(b);
  }
  w.map.reindex();
  return w;
}

inline constexpr fais::EntityId kStation = 900;

/// The street with the fire station 900 in building 202 and brigades 500 at road 100, 501 at 104.
inline fais::World street_with_brigades() {
  fais::World w = street_world();
  w.scenario.agents.push_back({kStation, fais::AgentKind::kFireStation, 202});
  w.scenario.agents.push_back({500, fais::AgentKind::kFireBrigade, 100});
  w.scenario.agents.push_back({501, fais::AgentKind::kFireBrigade, 104});
  return w;
}

}  // namespace fais_test::street
