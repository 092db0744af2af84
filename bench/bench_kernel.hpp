#pragma once
// `fais bench kernel`: the kernel's speed on sakae with 10 and 50 scripted fire brigades.
//   in-process     fais::kernel::Kernel alone (no DDS): begin_cycle / submit / end_cycle per
//                  cycle, with and without a run record
//   multi-process  the real gis, kernel and scripted_agent processes over DDS in lockstep:
//                  cycles/s and the phase times the kernel recorded
// Figures are printed, never asserted. Returns 0, or 1 when a part could not run.

#include <filesystem>
#include <vector>

namespace fais::bench {

struct KernelBenchOptions {
  std::vector<int> agents = {10, 50};  ///< fire brigades per run (each run adds the fire station)
  bool keep = false;                   ///< keep the scratch folder (logs, records) and print where
};

int bench_kernel(const std::filesystem::path& maps, const KernelBenchOptions& options = {});

}  // namespace fais::bench
