#pragma once
// fais::view_core's live half: what `fais view --live` has seen of a running system, cycle by
// cycle, and the JSON the page follows it from. No DDS here (viewer/src/live.cpp feeds it from
// kernel/world_delta, kernel/score, kernel/cycle and kernel/connect_reply), and no locking: the
// owner serialises calls.
//
// The kernel sends each cycle's world delta and score on two topics, whose writers a late joiner
// matches one at a time and whose samples may arrive in either order. A cycle is shown once both
// arrived. A cycle that never completes is dropped: before the first shown cycle at once (the
// viewer joined between the two samples), later once kGiveUpAfter newer cycles are complete
// (then a cycle with a delta but no score is shown with a null score).

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fais/core/world.hpp"

namespace fais::viewer {

/// A building whose fire state changed in a cycle (kernel/world_delta: temperature changes too).
struct LiveBuilding {
  EntityId id = kNoEntity;
  int fieryness = 0;
};

/// An agent after a cycle (kernel/world_delta lists every agent every cycle).
struct LiveAgent {
  EntityId id = kNoEntity;
  int x = 0;
  int y = 0;
  int water_l = 0;
  int hp = 0;
};

/// One kernel/world_delta sample.
struct LiveDelta {
  int cycle = 0;
  std::vector<LiveBuilding> buildings;
  std::vector<LiveAgent> agents;
};

/// One kernel/score sample.
struct LiveScore {
  int cycle = 0;
  double building_damage_score = 0;
  int buildings_on_fire = 0;
};

class LiveState {
public:
  /// Newer complete cycles after which an incomplete one is given up.
  static constexpr int kGiveUpAfter = 3;

  /// `world` as the gis served it; `domain` is only shown.
  LiveState(World world, int domain);

  void add(const LiveDelta& delta);
  void add(const LiveScore& score);
  /// kernel/cycle: the run's last cycle (KernelCycle::last_cycle).
  void set_last_cycle(int last_cycle);
  /// kernel/cycle SHUTDOWN: the run is over; nothing newer will come.
  void set_ended();
  /// kernel/connect_reply: `agent` is played by an agent process.
  void set_controlled(EntityId agent);

  /// The newest cycle shown, or nullopt before the first.
  std::optional<int> newest() const;
  /// The cycles shown so far, oldest first.
  std::vector<int> cycles() const;
  /// Each building's fieryness after `cycle`, for the buildings seen to change up to then.
  std::map<EntityId, int> fieryness_at(int cycle) const;

  /// GET /api/run in live mode: replay_json's keys (closures and targets empty: the kernel's
  /// config and the brigades' reports are not on DDS), run.live = true, and `live` as since().
  nlohmann::json run_json() const;
  /// GET /api/live?since=C: what is new after cycle C (C = -1: everything). Keys:
  ///   cycles, scores, on_fire: one entry per new cycle (score null where it never came)
  ///   fieryness: [[cycle, building, fieryness], ...], only where fieryness changed
  ///   states: [[cycle, agent, x, y, water_l, hp, status]] ("dead" at hp 0, else "")
  ///   controlled: every agent an agent process plays (all of them, not only new ones)
  ///   live: {state: "waiting"|"running"|"ended", newest, first, last_cycle (null if unknown),
  ///          joined_late: the first cycle shown is not cycle 1, so buildings that changed
  ///          before it show as unburnt until they change again}
  nlohmann::json since(int cycle) const;

private:
  struct Pending {
    std::optional<LiveDelta> delta;
    std::optional<LiveScore> score;
  };
  struct Shown {
    int cycle = 0;
    std::optional<double> score;
    int on_fire = 0;
    std::vector<LiveBuilding> fieryness;  ///< fieryness changes only
    std::vector<LiveAgent> agents;
  };
  void publish_ready();
  void publish(int cycle, const Pending& pending);
  nlohmann::json status_json() const;

  World world_;
  int domain_ = 0;
  nlohmann::json map_;  ///< map_json(world_.map)
  std::set<EntityId> scenario_agents_;
  std::map<int, Pending> pending_;
  std::vector<Shown> shown_;
  std::map<EntityId, int> fieryness_;  ///< current, for the change filter
  std::set<EntityId> controlled_;
  std::optional<int> last_cycle_;
  bool ended_ = false;
};

}  // namespace fais::viewer
