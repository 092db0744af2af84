#include "fais/station/valuation.hpp"

#include <algorithm>
#include <cmath>

#include "fais/core/geometry.hpp"

namespace fais::station {

ValuationConfig ValuationConfig::from(const Config& config) {
  ValuationConfig c;
  c.alpha = config.get_double("station.value.alpha", c.alpha);
  c.beta = config.get_double("station.value.beta", c.beta);
  c.gamma = config.get_double("station.value.gamma", c.gamma);
  c.neighbour_radius_m = config.get_double("station.value.neighbour-radius", c.neighbour_radius_m);
  c.hull_margin_m = config.get_double("station.value.hull-margin", c.hull_margin_m);
  c.hull_reach_m = config.get_double("station.value.hull-reach", c.hull_reach_m);
  return c;
}

Neighbourhood::Neighbourhood(const Map& map, double radius_m) : neighbours_(map.buildings.size()) {
  // A grid of radius-sized cells: each building looks at the 3x3 cells around it.
  const double cell_mm = std::max(1.0, radius_m * 1000);
  std::unordered_map<long long, std::vector<int>> grid;
  auto cell_of = [&](const Point& p) {
    return std::pair<long long, long long>{static_cast<long long>(std::floor(static_cast<double>(p.x) / cell_mm)),
                                           static_cast<long long>(std::floor(static_cast<double>(p.y) / cell_mm))};
  };
  auto key = [](long long cx, long long cy) { return cx * 1000003LL + cy; };
  for (std::size_t i = 0; i < map.buildings.size(); ++i) {
    const auto [cx, cy] = cell_of(map.buildings[i].centroid);
    grid[key(cx, cy)].push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < map.buildings.size(); ++i) {
    const Point c = map.buildings[i].centroid;
    const auto [cx, cy] = cell_of(c);
    std::vector<std::pair<double, int>> found;
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (const int j : it->second) {
          if (j == static_cast<int>(i)) continue;
          const double d = distance_mm(c, map.buildings[static_cast<std::size_t>(j)].centroid);
          if (d <= radius_m * 1000) found.emplace_back(d, j);
        }
      }
    }
    std::sort(found.begin(), found.end());
    for (const auto& [d, j] : found) neighbours_[i].push_back(j);
  }
}

bool believed_burning(const agent::AgentWorld& beliefs, EntityId building) {
  const agent::BuildingBelief* b = beliefs.building(building);
  return b != nullptr && is_burning(b->fieryness);
}

bool believed_unburnt(const agent::AgentWorld& beliefs, EntityId building) {
  const agent::BuildingBelief* b = beliefs.building(building);
  return b == nullptr || b->fieryness == 0;
}

int unburnt_neighbours(const Map& map, const Neighbourhood& near, const agent::AgentWorld& beliefs, int building_index) {
  int n = 0;
  for (const int j : near.of(building_index)) {
    if (believed_unburnt(beliefs, map.buildings[static_cast<std::size_t>(j)].id)) ++n;
  }
  return n;
}

}  // namespace fais::station
