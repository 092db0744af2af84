#include "fais/sim_fire/standalone.hpp"

#include <chrono>
#include <cstdio>
#include <ostream>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/sim_fire/fire_model.hpp"

namespace fais::sim_fire {

int run_standalone_command(const StandaloneOptions& options, StopLatch& stop, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const World world = gis::load_map_folder(options.map_dir);
  const Config config = gis::load_map_config(options.map_dir);
  const FireConfig fire_config = FireConfig::from(config);
  const std::uint64_t seed = options.seed.value_or(world.seed);
  CacheOutcome cache;
  ViewFactors factors = load_or_compute(world.map, RadiationConfig::from(config), seed, options.cache_dir, &cache);
  out << "firesim: " << world.map.name << ", " << world.map.buildings.size() << " buildings, "
      << world.scenario.fires.size() << " scenario fires, seed " << seed << "; view factors "
      << (cache.status == CacheOutcome::Status::kHit ? "cached" : "computed") << " in "
      << static_cast<int>(cache.milliseconds) << " ms" << std::endl;

  FireModel model(world, fire_config, std::move(factors), seed);
  std::vector<CycleRow> rows;
  char line[160];
  for (int c = 1; c <= options.cycles; ++c) {
    if (stop.stopped()) {
      out << "firesim: interrupted after cycle " << (c - 1) << std::endl;
      break;
    }
    model.step();
    rows.push_back(summarise(model, world.map));
    const CycleRow& r = rows.back();
    if (c % std::max(1, options.cycles / 10) == 0 || c == options.cycles) {
      std::snprintf(line, sizeof line, "cycle %4d  burning %4u  burnt out %4u  burnt area %6.2f%%  score %.4f", r.cycle,
                    r.burning, r.burnt_out, 100 * r.burnt_area_ratio, r.damage_score);
      out << line << std::endl;
    }
  }
  if (!options.csv.empty()) {
    write_csv(options.csv, rows);
    out << "firesim: wrote " << rows.size() << " rows to " << options.csv.string() << std::endl;
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::snprintf(line, sizeof line, "firesim: %zu cycles in %.2f s; final score %.4f, burnt area %.2f%%", rows.size(), s,
                rows.empty() ? 1.0 : rows.back().damage_score, rows.empty() ? 0.0 : 100 * rows.back().burnt_area_ratio);
  out << line << std::endl;
  return kExitOk;
}

}  // namespace fais::sim_fire
