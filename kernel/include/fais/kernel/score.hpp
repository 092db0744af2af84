#pragma once
// The fire score of a cycle (rcrs-model.md 5, BuildingDamageScoreFunction) and the burnt-area
// ratio. Factors come from score.cfg (score.standard.building-fire.*), same on every map.

#include <array>
#include <cstdint>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"

namespace fais::kernel {

/// Fieryness 0..8 (rcrs-model.md 1.10): 0 unburnt, 1-3 on fire, 4 water damage, 5-7 extinguished
/// after burning, 8 burnt out.
using Fieryness = std::uint8_t;
inline bool on_fire(Fieryness f) { return is_burning(f); }
/// Burnt at least in part: on fire now, or extinguished or out after burning.
inline bool has_burnt(Fieryness f) { return is_burning(f) || (f >= 5 && f <= 8); }

struct ScoreConfig {
  /// factor[f] for fieryness f; UNBURNT's 1.0 is hard-coded in the server.
  std::array<double, 9> factor{1.0, 0.66, 0.33, 0.0, 0.90, 0.75, 0.5, 0.25, 0.0};
  bool absolute = false;  ///< score.standard.building-fire.absolute: numerator alone
  static ScoreConfig from(const Config& config);
};

struct CycleScore {
  double building_damage_score = 1.0;  ///< 1 = the untouched city
  double burnt_ratio = 0.0;            ///< floor area that has burnt / all floor area
  std::uint32_t buildings_on_fire = 0;
  std::uint32_t buildings_burnt_out = 0;
};

/// score = sum_b A_b I_b factor(f_b) / sum_b A_b I_b over every building (refuges, centres and
/// gas stations included), A_b = ground area x floors, I_b = importance (gas stations 5).
/// burnt_ratio = sum of A_b over buildings with has_burnt(f_b) / sum of A_b: FAIS's own measure
/// of how much of the city the fire reached, unweighted by importance.
/// `fieryness` is indexed like map.buildings.
CycleScore score_cycle(const Map& map, const std::vector<Fieryness>& fieryness, const ScoreConfig& config);

}  // namespace fais::kernel
