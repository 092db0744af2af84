#pragma once
// `./fais firesim --map DIR --cycles N [--seed S | --seeds A-B] [--csv FILE]`: the fire model
// alone (no DDS), from the scenario's fires with no brigades: the base for training the predictor
// and for benchmarks. With --seeds, one run per seed, each in a city of its own (the seed is the
// map's random.seed, so floors and materials are drawn anew), summarised as mean and standard
// deviation per cycle.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>

#include "fais/core/stop_signal.hpp"

namespace fais::sim_fire {

struct StandaloneOptions {
  std::filesystem::path map_dir;
  int cycles = 0;  ///< 0: the map's kernel.timesteps (300 when it sets none)
  std::optional<std::uint64_t> seed;
  /// --seeds A-B: every seed from first to last, inclusive; replaces `seed`.
  std::optional<std::pair<std::uint64_t, std::uint64_t>> seeds;
  std::filesystem::path cache_dir;  ///< view-factor cache; empty: none
  std::filesystem::path csv;        ///< empty: a table on `out`
};

/// Loads the map, runs the model and prints progress (a line per tenth) and the final figures on
/// `out`; writes the CSV when asked. Returns an exit code; throws InputError on a bad map.
int run_standalone_command(const StandaloneOptions& options, StopLatch& stop, std::ostream& out);

/// "A-B" (A <= B) or "A" -> the seeds' range; InputError naming --seeds otherwise.
std::pair<std::uint64_t, std::uint64_t> parse_seed_range(const std::string& text);

}  // namespace fais::sim_fire
