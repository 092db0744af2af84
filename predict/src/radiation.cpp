#include "fais/predict/radiation.hpp"

namespace fais::predict {

Radiation radiation_into(const Map& map, const sim_fire::FireConfig& fire, const sim_fire::ViewFactors& factors) {
  Radiation into(map.buildings.size());
  if (factors.targets.empty()) return into;
  // The model's own capacities and wall areas (rcrs-model.md 1.2), from a model of a city with no fire.
  const sim_fire::FireModel model(map, Scenario{}, fire, sim_fire::ViewFactors{}, 0);
  const auto states = model.buildings();
  for (std::size_t source = 0; source < factors.targets.size(); ++source) {
    const double emits = states[source].total_wall_area_m2 * fire.radiation_coefficient * sim_fire::kStefanBoltzmann;
    for (const sim_fire::ViewFactors::Target& t : factors.targets[source]) {
      const double capacity = states[t.building].capacity;
      if (capacity <= 0 || t.fraction <= 0) continue;
      into[t.building].push_back({static_cast<int>(source), t.fraction * emits / capacity});
    }
  }
  return into;
}

Radiation radiation_of(const World& world, const Config& config, std::uint64_t seed, const std::filesystem::path& cache_dir) {
  const sim_fire::ViewFactors factors = sim_fire::load_or_compute(world.map, sim_fire::RadiationConfig::from(config), seed, cache_dir);
  return radiation_into(world.map, sim_fire::FireConfig::from(config), factors);
}

}  // namespace fais::predict
