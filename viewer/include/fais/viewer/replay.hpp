#pragma once
// fais::view_core: a run folder (run.json, run.sqlite, agent_<id>.json, the map it names) read
// back whole, and the JSON the viewer page replays it from. No HTTP here: fais_view serves it.
//
// Bad input throws fais::InputError with one line "<place>: <fault>" (no such folder, no
// run.sqlite, a run.json without its map, a map that does not load).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fais/core/world.hpp"
#include "fais/kernel/run_record.hpp"
#include "fais/kernel/traffic.hpp"

namespace fais::viewer {

/// One entry of a FAIS brigade report's "targets": from `cycle` on, the brigade followed `plan`
/// towards `target` (kNoEntity: a plan without a target, such as rest).
struct TargetChange {
  int cycle = 0;
  std::string plan; ///< "mission" (the station's order), "own fire", "refill", "wander", ...
  EntityId target = kNoEntity;
  friend bool operator==(const TargetChange&, const TargetChange&) = default;
};

/// Everything the page shows of one run.
struct Replay {
  std::filesystem::path folder;
  nlohmann::json run;   ///< run.json as written by fais_run
  World world;          ///< the map loaded with the run's map folder, scenario and seed
  std::vector<kernel::CycleRow> cycles;
  std::vector<kernel::Recorded<kernel::BuildingChangeRow>> building_changes;
  std::vector<kernel::Recorded<kernel::AgentStateRow>> agent_states;
  /// Table ignition: every building that caught fire, with its cycle and cause.
  std::vector<kernel::Recorded<kernel::IgnitionRow>> ignitions;
  /// The kernel's fais.traffic.closures (the record has no closure events: closures are config).
  std::vector<kernel::RoadClosure> closures;
  /// Per brigade, from its report; brigades whose report has no "targets" (scripted, B0) are absent.
  std::map<EntityId, std::vector<TargetChange>> targets;
};

/// Reads `run_folder`. Relative paths in run.json (map folder, scenario, kernel configs) are
/// taken from `root`, the repository fais_run ran in.
Replay read_replay(const std::filesystem::path& run_folder, const std::filesystem::path& root = ".");

/// Each building's fieryness after `cycle`, for the buildings with a change up to then; every
/// other building is still 0 (unburnt). Changes must be in cycle order, as the record reads them.
std::map<EntityId, int> fieryness_at(const std::vector<kernel::Recorded<kernel::BuildingChangeRow>>& changes, int cycle);

/// The map part of the page's data, shared by replay and live mode: extent: [w, h] in mm;
/// buildings/roads: [{id, outline: [x0, y0, x1, y1, ...] mm, centroid, use|hydrant}].
nlohmann::json map_json(const Map& map);

/// One scenario agent as the page lists it, before any state: {id, kind: "brigade"|"station",
/// controlled, states: [], targets: []}.
nlohmann::json agent_json(const AgentStart& agent, bool controlled);

/// The page's data (GET /api/run). Keys:
///   run: {folder, map, seed, team, status, cycles}
///   extent: [w, h] in mm; buildings/roads: [{id, outline: [x0, y0, x1, y1, ...] mm, centroid, use|hydrant}]
///   closures: [{road, open_at}]
///   cycles, scores, on_fire: one entry per recorded cycle (score null where the record has none)
///   fieryness: [[cycle, building, fieryness], ...], only where fieryness changed (not temperature)
///   agents: [{id, kind: "brigade"|"station", controlled, states: [[cycle, x, y, water_l, hp, status]],
///             targets: [[cycle, plan, target]]}]
nlohmann::json replay_json(const Replay& replay);

}  // namespace fais::viewer
