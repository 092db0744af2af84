#pragma once
// `./fais dataset`: examples for the prediction networks from the standalone fire model (issue
// 14). Each scenario: random fire starts on a map, the fire model's burn-rate draws seeded anew,
// random spraying (so that put-out and half-burnt states appear), and partial sight: every
// cycle, each building is seen (its fieryness and temperature reach the station's knowledge)
// with a probability drawn per scenario, a burning one more often (brigades report fires).
// Examples are taken every few cycles from the knowledge only; targets come from the truth.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "fais/predict/features.hpp"

namespace fais::predict {

inline constexpr std::array<int, 3> kHorizons{1, 3, 5};

/// One example. kind kIgnite: a building not burning (truth) near a fire the station knows;
/// ignites[h]: it burns within kHorizons[h] cycles. kind kWater: a building burning (truth) that
/// the station believes burning; water_l: the water that would put it out now (its energy above
/// the ignition point over the water's cooling per litre, rcrs-model.md 1.8).
struct Example {
  enum class Kind : std::uint8_t { kIgnite, kWater };
  std::string map;
  int scenario = 0;
  int cycle = 0;
  EntityId building = kNoEntity;
  Kind kind = Kind::kIgnite;
  Features x{};
  std::array<int, 3> ignites{};
  /// The fire-model baseline: the model run forward from the station's knowledge (its believed
  /// fires ignited, everything else as the city starts) says it burns within kHorizons[h].
  std::array<int, 3> model_says{};
  double water_l = 0;
  /// "map/scenario": the unit a split keeps on one side.
  std::string group() const { return map + "/" + std::to_string(scenario); }
};

struct DatasetOptions {
  std::vector<std::filesystem::path> maps;
  int scenarios_per_map = 40;
  int cycles = 45;            ///< steps per scenario
  int sample_every = 4;       ///< examples every this many cycles
  std::uint64_t seed = 1;
  std::filesystem::path cache_dir;  ///< view-factor cache (empty: none)
};

/// progress(done, total) after each scenario.
std::vector<Example> generate_dataset(const DatasetOptions& options, const std::function<void(int, int)>& progress);

/// CSV: map,scenario,cycle,building,kind,<feature names>,ignites_1,ignites_3,ignites_5,water_l,
/// model_1,model_3,model_5.
void write_csv(std::ostream& out, const std::vector<Example>& examples);
/// Throws InputError "<file>:<line>: <fault>" for a header that does not match feature_names()
/// or a malformed row.
std::vector<Example> read_csv(const std::filesystem::path& file);

}  // namespace fais::predict
