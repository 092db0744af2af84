#include "fais/kernel/agent_health.hpp"

#include <algorithm>
#include <cmath>

namespace fais::kernel {

HealthConfig HealthConfig::from(const Config& config) {
  HealthConfig c;
  c.p_slight = config.get_double("fais.damage.fire.p-slight", c.p_slight);
  c.p_serious = config.get_double("fais.damage.fire.p-serious", c.p_serious);
  c.p_critical = config.get_double("fais.damage.fire.p-critical", c.p_critical);
  c.brigade_multiplier = config.get_double("fais.damage.fire.brigade-multiplier", c.brigade_multiplier);
  c.refuge_heals = config.get_bool("fais.damage.refuge-heals", c.refuge_heals);
  return c;
}

int Health::damage() const { return static_cast<int>(std::lround(fire_damage)); }

void step_health(Health& health, bool in_burning_building, bool in_refuge, bool is_brigade, const HealthConfig& config,
                 std::mt19937_64& rng) {
  if (!health.alive()) return;
  if (in_refuge) {
    if (config.refuge_heals) health.fire_damage = health.fire_damage < 0.5 ? 0 : health.fire_damage / 2;
    return;
  }
  if (in_burning_building) {
    // One uniform draw picks slight, serious, critical or nothing (probabilities add up to 0.7).
    const double u = std::uniform_real_distribution<double>(0, 1)(rng);
    double injury = 0;
    if (u < config.p_critical) injury = config.critical;
    else if (u < config.p_critical + config.p_serious) injury = config.serious;
    else if (u < config.p_critical + config.p_serious + config.p_slight) injury = config.slight;
    health.fire_damage += injury * (is_brigade ? config.brigade_multiplier : 1.0);
  }
  if (health.fire_damage > 0) {
    const double noise = std::normal_distribution<double>(config.noise_mean, config.noise_sd)(rng);
    health.fire_damage += config.k * health.fire_damage * health.fire_damage + config.l + noise;
  }
  health.hp = std::max(0, health.hp - health.damage());
}

}  // namespace fais::kernel
