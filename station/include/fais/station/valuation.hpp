#pragma once
// Building value (paper, section 5.1, equation 1):
//
//     V(b) = beta N(b) + gamma HV(b) - alpha sum_{i in J} d_i(b)
//
// N(b): b's unburnt neighbours (what is lost if b's fire spreads); HV(b): how open the city is
// ahead of b, outward from the fire's border (hull.hpp); J: the free brigades whose domain holds b,
// d_i(b) the path distance of brigade i to b (what it costs to go). Everything from the station's
// beliefs (agent::AgentWorld), never ground truth.

#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/core/config.hpp"
#include "fais/core/world.hpp"

namespace fais::station {

struct ValuationConfig {
  double alpha = 0.01;  ///< per metre of distance, summed over J
  double beta = 1.0;    ///< per unburnt neighbour
  double gamma = 0.02;  ///< per metre of HV
  /// Buildings whose centroids are this close are neighbours (the fire model's heat reaches far
  /// further, but N(b) counts what b's fire takes next).
  double neighbour_radius_m = 30;
  double hull_margin_m = 10;   ///< HV: half-width of the corridor along the bisector
  double hull_reach_m = 150;   ///< HV: how far ahead it looks; nothing burning within: HV = this
  /// From `station.value.*` keys of the station's config file; the rest keep their defaults.
  static ValuationConfig from(const Config& config);
};

/// Which buildings neighbour which, from the map once (centroid distance).
class Neighbourhood {
public:
  Neighbourhood(const Map& map, double radius_m);
  /// b's neighbours (map indices of buildings), nearest first.
  const std::vector<int>& of(int building_index) const { return neighbours_[static_cast<std::size_t>(building_index)]; }

private:
  std::vector<std::vector<int>> neighbours_;
};

/// Believed burning: fieryness 1-3 (rcrs-model.md 1.10).
bool believed_burning(const agent::AgentWorld& beliefs, EntityId building);
/// Believed unburnt: never heard of, or fieryness 0.
bool believed_unburnt(const agent::AgentWorld& beliefs, EntityId building);

/// N(b).
int unburnt_neighbours(const Map& map, const Neighbourhood& near, const agent::AgentWorld& beliefs, int building_index);

/// V(b) from its parts.
inline double building_value(const ValuationConfig& c, int unburnt, double hull_value_m, double distance_sum_m) {
  return c.beta * unburnt + c.gamma * hull_value_m - c.alpha * distance_sum_m;
}

}  // namespace fais::station
