#include "bench_predict.hpp"

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "fais/gis/map_loader.hpp"
#include "fais/predict/features.hpp"
#include "fais/predict/network.hpp"
#include "fais/predict/radiation.hpp"
#include "stats.hpp"

namespace fais::bench {

int bench_predict() {
  using Clock = std::chrono::steady_clock;
  const World world = gis::load_map_folder(std::filesystem::path(FAIS_SOURCE_DIR) / "maps/paris", gis::LoadOptions{});
  const auto t0 = Clock::now();
  const Config config = gis::load_map_config(std::filesystem::path(FAIS_SOURCE_DIR) / "maps/paris", std::nullopt);
  const predict::Layout layout(world.map, predict::radiation_of(world, config, world.seed, {}));
  const double layout_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  const auto dir = std::filesystem::path(FAIS_SOURCE_DIR) / "predict/networks";
  const predict::Network ignition = predict::Network::load(dir / "ignition.net", 3);
  const predict::Network water = predict::Network::load(dir / "water.net", 1);
  const int n = std::min<int>(1000, static_cast<int>(world.map.buildings.size()));
  std::mt19937_64 rng(1);
  predict::Knowledge k(world.map.buildings.size());
  for (auto& s : k) {
    if (rng() % 3 == 0) s = predict::Seen{static_cast<int>(rng() % 30), static_cast<int>(rng() % 9), static_cast<int>(rng() % 600)};
  }
  std::vector<double> ms;
  double sink = 0;
  for (int cycle = 30; cycle < 130; ++cycle) {
    const auto c0 = Clock::now();
    for (int b = 0; b < n; ++b) {
      const auto x = predict::features(layout, k, b, cycle);
      sink += ignition.run(x)[0];
      if (predict::known_burning(k[static_cast<std::size_t>(b)])) sink += water.run(x)[0];
    }
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - c0).count());
  }
  std::printf("predict: paris, %d buildings a cycle (a third known, %s), 100 cycles: features + ignition (+ water for those believed burning)\n", n,
              "knowledge drawn at random");
  std::printf("  per cycle: median %.3f ms, p95 %.3f ms, max %.3f ms; layout of %zu buildings (with its view factors) built once in %.1f ms (checksum %.3f)\n", median(ms),
              percentile(ms, 0.95), *std::max_element(ms.begin(), ms.end()), world.map.buildings.size(), layout_ms, sink);
  return 0;
}

}  // namespace fais::bench
