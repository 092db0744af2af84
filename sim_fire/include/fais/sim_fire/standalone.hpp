#pragma once
// `./fais firesim --map DIR --cycles N [--seed S] [--csv FILE]`: the fire model alone (no DDS),
// from the scenario's fires with no brigades: the base for training the predictor and for
// benchmarks.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>

#include "fais/core/stop_signal.hpp"

namespace fais::sim_fire {

struct StandaloneOptions {
  std::filesystem::path map_dir;
  int cycles = 300;
  std::optional<std::uint64_t> seed;
  std::filesystem::path cache_dir;  ///< view-factor cache; empty: none
  std::filesystem::path csv;        ///< empty: a table on `out`
};

/// Loads the map, runs the model and prints progress (a line per tenth) and the final figures on
/// `out`; writes the CSV when asked. Returns an exit code; throws InputError on a bad map.
int run_standalone_command(const StandaloneOptions& options, StopLatch& stop, std::ostream& out);

}  // namespace fais::sim_fire
