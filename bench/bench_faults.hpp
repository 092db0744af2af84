#pragma once
// `fais bench faults`: what channel noise and transport loss do to a sakae run with talking
// scripted brigades: messages sent, delivered and dropped, repairs, cycles per second and score.

#include <filesystem>

namespace fais::bench {

struct FaultBenchOptions {
  int agents = 10;
  int cycles = 100;
};

/// Runs `fais run` once per level and prints one line per run; returns an exit code.
int bench_faults(const std::filesystem::path& maps, const FaultBenchOptions& options);

}  // namespace fais::bench
