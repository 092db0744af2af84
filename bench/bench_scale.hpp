#pragma once
// `fais bench scale`: a full team of processes (issue 11). For kobe with 10, 30 and 60 scripted
// brigades and paris with 90, each with the scenario's fire station as a scripted agent too, and
// kobe 60 and paris 90 as the FAIS team with its station (issue 25), one
// `fais run --station` each in lockstep: launch to the first cycle, cycles
// per second, loopback datagrams and bytes per cycle, the DDS samples the kernel writes and
// takes per cycle, resident memory and threads per agent process, each agent's CPU per cycle,
// and the kernel's phase times. Printed, never asserted.

#include <filesystem>
#include <string>
#include <vector>

namespace fais::bench {

struct ScaleCase {
  std::string map;
  int agents = 0;
  int cycles = 0;
  /// `fais run --team`: scripted (the talking test team: the transport's cost) or fais (what users
  /// run: the FAIS brigades and station thinking).
  std::string team = "scripted";
};

struct ScaleBenchOptions {
  /// Default: kobe 10, 30, 60 for 250 cycles and paris 90 for 100 with the scripted team; kobe 60
  /// and paris 90 again with the FAIS team.
  std::vector<ScaleCase> cases = {{"kobe", 10, 250},          {"kobe", 30, 250},           {"kobe", 60, 250},
                                  {"paris", 90, 100},         {"kobe", 60, 250, "fais"},   {"paris", 90, 100, "fais"}};
  bool keep = false;  ///< keep the run folders (printed)
};

int bench_scale(const std::filesystem::path& maps, const ScaleBenchOptions& options);

}  // namespace fais::bench
