// `fais bench firesim`: the fire simulator's set-up (view factors cold and cached, model
// construction) and time per step on each bundled map, from the scenario's fires with no
// brigades. Printed, never asserted. Issue 4's targets on 2 cores: cold set-up under 1 s,
// cached under 0.1 s, a step under 2 ms.
#include "bench_firesim.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "fais/gis/map_loader.hpp"
#include "fais/sim_fire/fire_model.hpp"
#include "stats.hpp"

namespace fais::bench {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

int bench_firesim(const std::filesystem::path& maps, int cycles) {
  const auto cache = std::filesystem::temp_directory_path() / ("fais_bench_firesim_" + std::to_string(::getpid()));
  std::printf("firesim: set-up and step time, scenario fires, no brigades, %d cycles (cache in %s, removed after)\n", cycles,
              cache.c_str());
  for (const char* name : {"test", "sakae", "kobe", "paris"}) {
    const auto dir = maps / name;
    if (!std::filesystem::exists(dir)) continue;
    const World world = gis::load_map_folder(dir);
    const Config config = gis::load_map_config(dir);
    const auto radiation = sim_fire::RadiationConfig::from(config);
    const auto fire_config = sim_fire::FireConfig::from(config);

    auto t0 = Clock::now();
    sim_fire::ViewFactors cold = sim_fire::compute_view_factors(world.map, radiation, world.seed);
    const double cold_ms = ms_since(t0);
    sim_fire::CacheOutcome first, second;
    sim_fire::load_or_compute(world.map, radiation, world.seed, cache, &first);
    t0 = Clock::now();
    sim_fire::ViewFactors cached = sim_fire::load_or_compute(world.map, radiation, world.seed, cache, &second);
    const double cached_ms = ms_since(t0);
    t0 = Clock::now();
    sim_fire::FireModel model(world, fire_config, std::move(cached), world.seed);
    const double model_ms = ms_since(t0);
    std::uint64_t rays = 0;
    for (auto r : cold.rays) rays += r;

    std::vector<double> steps;
    for (int c = 0; c < cycles; ++c) {
      t0 = Clock::now();
      model.step();
      steps.push_back(ms_since(t0));
    }
    // The checkpoint a simulator of a run writes after every cycle (issue 5: --kill restarts):
    // the whole state, written to a temporary file and renamed.
    std::vector<double> saves, states;
    std::size_t checkpoint_bytes = 0;
    for (int i = 0; i < 20; ++i) {
      t0 = Clock::now();
      const std::string state = model.save();
      states.push_back(ms_since(t0));
      t0 = Clock::now();
      model.save_file(cache / "checkpoint");
      saves.push_back(ms_since(t0));
    }
    checkpoint_bytes = std::filesystem::file_size(cache / "checkpoint");
    const auto row = sim_fire::summarise(model, world.map);
    std::printf("firesim %-6s %4zu buildings %7llu rays  view factors cold %7.1f ms  cached %5.2f ms (%s)  model %5.1f ms  "
                "step median %.3f ms  p95 %.3f ms  max %.3f ms  final score %.4f  checkpoint %zu kB: state %.2f ms, state + file %.2f ms (medians)\n",
                name, world.map.buildings.size(), static_cast<unsigned long long>(rays), cold_ms, cached_ms,
                sim_fire::to_string(second.status), model_ms, percentile(steps, 0.5), percentile(steps, 0.95),
                percentile(steps, 1.0), row.damage_score, checkpoint_bytes / 1024, percentile(states, 0.5), percentile(saves, 0.5));
  }
  std::error_code ignored;
  std::filesystem::remove_all(cache, ignored);
  return 0;
}

}  // namespace fais::bench
