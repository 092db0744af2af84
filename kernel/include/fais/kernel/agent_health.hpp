#pragma once
// Damage and HP of agents (rcrs-model.md 6): a fire brigade inside a burning building is hurt as
// the server's misc simulator did before 2021 (processBurningBuildings, since commented out);
// damage then grows as d <- d + k d^2 + l + N(mean, sd) each cycle and HP falls by round(d).
// In a refuge there is no progression and, as the FAIS issue asks, damage falls back: it halves
// each cycle (the server neither progresses nor heals; our choice, a config switch restores it).

#include <cstdint>
#include <random>

#include "fais/core/config.hpp"

namespace fais::kernel {

struct HealthConfig {
  // Injury drawn per cycle in a burning building: P(slight), P(serious), P(critical) and their
  // damage (rcrs-model.md 6), times the fire-brigade multiplier.
  double p_slight = 0.4, p_serious = 0.2, p_critical = 0.1;
  double slight = 5, serious = 20, critical = 100;
  double brigade_multiplier = 0.2;
  // Fire damage progression (MiscParameters): k, l, noise N(mean, sd).
  double k = 0.00025, l = 0.03, noise_mean = 0.1, noise_sd = 0.01;
  bool refuge_heals = true;  ///< fais.damage.refuge-heals; false = the server (no change)
  /// Keys fais.damage.* override the defaults above (misc.cfg has no fire-injury keys).
  static HealthConfig from(const Config& config);
};

/// One agent's health. hp 10000 at start; dead at 0.
struct Health {
  int hp = 10000;
  double fire_damage = 0;  ///< the fire accumulator d
  int damage() const;      ///< round(d): HP lost per cycle
  bool alive() const { return hp > 0; }
};

/// One cycle of health for one agent. `in_burning_building`: the agent stands in a building with
/// fieryness 1-3; `in_refuge`: in a refuge. Draws from `rng` only when needed, in a fixed order
/// (injury, then noise), so a run is reproducible from the seed.
void step_health(Health& health, bool in_burning_building, bool in_refuge, bool is_brigade, const HealthConfig& config,
                 std::mt19937_64& rng);

}  // namespace fais::kernel
