#include "fais/kernel/score.hpp"

#include "fais/core/error.hpp"

namespace fais::kernel {

ScoreConfig ScoreConfig::from(const Config& config) {
  ScoreConfig c;
  const char* keys[9] = {nullptr, "heating", "burning", "inferno", "water-damage", "minor-damage", "moderate-damage",
                         "severe-damage", "burnt-out"};
  for (int f = 1; f <= 8; ++f) {
    const std::string key = std::string("score.standard.building-fire.") + keys[f];
    c.factor[static_cast<std::size_t>(f)] = config.get_double(key, c.factor[static_cast<std::size_t>(f)]);
  }
  c.absolute = config.get_bool("score.standard.building-fire.absolute", false);
  return c;
}

CycleScore score_cycle(const Map& map, const std::vector<Fieryness>& fieryness, const ScoreConfig& config) {
  if (fieryness.size() != map.buildings.size()) throw Error("score_cycle: one fieryness per building expected");
  CycleScore s;
  double weighted = 0, weight = 0, burnt_area = 0, area = 0;
  for (std::size_t i = 0; i < map.buildings.size(); ++i) {
    const Building& b = map.buildings[i];
    const Fieryness f = fieryness[i] <= 8 ? fieryness[i] : 8;
    const double total = b.total_area_m2();
    weighted += total * b.importance * config.factor[f];
    weight += total * b.importance;
    area += total;
    if (has_burnt(f)) burnt_area += total;
    if (on_fire(f)) ++s.buildings_on_fire;
    if (f == 8) ++s.buildings_burnt_out;
  }
  s.building_damage_score = config.absolute ? weighted : (weight > 0 ? weighted / weight : 1.0);
  s.burnt_ratio = area > 0 ? burnt_area / area : 0.0;
  return s;
}

}  // namespace fais::kernel
