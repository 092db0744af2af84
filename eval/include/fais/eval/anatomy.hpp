#pragma once
// The anatomy of a run (issue 27, item 2): why a team scored what it did, every figure computed
// from the run's record (run.sqlite, kernel/RECORD.md) and nothing else:
//   - the fires: buildings that caught fire, by cause (table ignition);
//   - how fast water came: cycles from a building's first ignition to the first water the fire
//     simulator accepted on it (command rows `extinguish_check`), and the buildings that caught
//     fire and never got any;
//   - where the water went: litres by the target's fieryness at the end of the cycle before
//     (building_change), and litres on buildings that burnt out anyway (fieryness 8 at the end);
//   - what the brigades did: agent-cycles by the kernel's status (agent_state), with "refilling"
//     for a brigade whose tank grew that cycle;
//   - what the radio carried: messages by fate (table message).
//   - what the station knew: the burning buildings it knew of against those on fire, per cycle,
//     from its report beside the record (add_station_knowledge).
// Not here yet: what the brigades knew (their reports do not list it per cycle).

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fais::eval {

struct RunAnatomy {
  int cycles = 0;
  /// Buildings that caught fire, by cause: scenario, random, gas_station, spread (a building that
  /// reignites counts again).
  std::map<std::string, int> ignitions;
  int buildings_ignited = 0;                   ///< distinct buildings that caught fire
  std::optional<double> median_cycles_to_water;  ///< over those that got water after catching fire
  int never_sprayed = 0;                       ///< caught fire, never got water after it
  /// Litres the fire simulator accepted, by the target's fieryness (0-8) the cycle before.
  std::array<std::int64_t, 9> water_by_fieryness{};
  std::int64_t water_l = 0;                    ///< all accepted water
  std::int64_t water_on_burnt_out_l = 0;       ///< on buildings at fieryness 8 after the last cycle
  /// Agent-cycles of fire brigades by what they did: the kernel's status (moving, stopped,
  /// extinguishing, resting, idle, dead, uncontrolled) and "refilling" (tank grew; counted
  /// instead of the status).
  std::map<std::string, std::int64_t> brigade_cycles;
  std::map<std::string, std::int64_t> messages;  ///< messages by fate ("delivered", "over_bandwidth", ...)
  std::vector<int> on_fire_by_cycle;           ///< index c: buildings at fieryness 1-3 after cycle c
  /// Mean over the cycles with a fire of min(1, fires the station knew / buildings on fire); absent
  /// without a station report that lists them.
  std::optional<double> station_knew_share;
};

/// Reads `record` (a run.sqlite). Throws fais::Error naming the file, or fais::InputError for a
/// row it cannot read (an extinguish_check detail that is not "target T water W").
RunAnatomy anatomy_of(const std::filesystem::path& record);

/// Adds what the station knew, from the report in `run_folder` (an agent_*.json with
/// "fires_known_by_cycle", which the FAIS station writes). Nothing when there is none.
void add_station_knowledge(RunAnatomy& anatomy, const std::filesystem::path& run_folder);

/// The anatomy as text, a figure a line, for `fais report`.
std::string anatomy_text(const RunAnatomy& anatomy);

}  // namespace fais::eval
