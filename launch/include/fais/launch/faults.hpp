#pragma once
// Fault injection of `fais run` (issue 5), parsed from its options: channel noise for the
// kernel's comms model, transport loss per process group, and process kills with restarts. All
// seeded by the run's seed, all written into run.json.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "fais/core/config.hpp"

namespace fais::launch {

/// --noise: "F/D" sets input failure probability F and input dropout probability D on every
/// channel; "CH=F/D" on channel CH only (later specs win). Output noise is switched off on the
/// channels named, so the level is exactly what the option says (rcrs-model.md 4: ChainedNoise,
/// failure then dropout). Returns the cfg text merged over the map's config (comms.channels.*),
/// or InputError naming the spec.
std::string noise_config(const std::vector<std::string>& specs, const Config& map_config);

/// --drop: "GROUP=PERCENT" (GROUP gis, kernel, firesim or agents) or "PERCENT" (= agents).
std::map<std::string, int> parse_drops(const std::vector<std::string>& specs);

/// --kill "PROCESS@CYCLE[:after-update][+DELAY]": SIGKILL the process when the launcher sees the
/// kernel begin CYCLE, start it again DELAY later (default 2s; "500ms", "3s"). PROCESS is firesim
/// or agent_<id>. ":after-update" (firesim only) crashes it at an exact point instead: right after
/// its update of CYCLE reached the kernel and before its checkpoint of CYCLE is written, the
/// moment a restart from the checkpoint is hardest.
struct Kill {
  std::string process;
  int cycle = 0;
  bool after_update = false;
  std::chrono::milliseconds delay{2000};
  std::string spec;  ///< as given
};
Kill parse_kill(const std::string& spec);

}  // namespace fais::launch
