#pragma once
// What a brigade can do from where it stands, for whichever policy decides (policy.hpp): the
// heuristic layer's options (paper, section 4.1). Paths over the roads it believes open (BFS by
// default), toward one goal or the nearest of several; a shot within the per-cycle limit and the
// tank; the way to water (a refuge first, else the nearest refill point); where to stand for a
// building; and the wander goal. DDS-free; reads the brigade's beliefs and road knowledge; of its
// own it keeps only the hydrants its policy found held by another brigade.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/agent/road_knowledge.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/core/world.hpp"

namespace fais::brigade {

/// Which plan a decision follows, for logs and tests.
enum class Plan { kRest, kRefuge, kRefill, kMission, kOwnFire, kWander };

struct Decision {
  enum class Action { kRest, kMove, kExtinguish };
  Plan plan = Plan::kRest;
  Action action = Action::kRest;
  std::vector<EntityId> path;  ///< kMove: from the brigade's area to the goal
  EntityId target = kNoEntity; ///< kExtinguish, or the building it heads for
  int water_l = 0;             ///< kExtinguish
  bool no_path = false;        ///< it wanted to move but no path reaches its goal
  std::vector<std::string> rules;  ///< core rules that changed this decision, by name
};

/// The physical limits a brigade's moves obey (BrigadeConfig's, from the map's resq-fire keys).
struct MoveLimits {
  int extinguish_max_l = 1000;      ///< fire.extinguish.max-sum: water per brigade per cycle
  int extinguish_range_mm = 50000;  ///< fire.extinguish.max-distance
  int tank_max_l = 15000;           ///< fire.tank.maximum
  int sight_range_mm = 30000;       ///< perception.los.max-distance
  bool infernos_last = false;       ///< nearest_fire takes fieryness 3 after every younger fire
};

/// Wander mode's goal (Moves::wander_goal, FAIS's search when its sector is all fresh): the
/// nearest building with no news, else the one with the oldest, among those `hops` reaches.
std::optional<EntityId> stalest_building(const Map& map, const RoadGraph& graph, const agent::AgentWorld& beliefs, const std::vector<int>& hops);

class Moves {
public:
  /// Everything given must outlive the moves.
  Moves(const World& world, const RoadGraph& graph, const agent::AgentWorld& beliefs, agent::RoadKnowledge& roads, MoveLimits limits);

  const World& world() const { return world_; }
  const RoadGraph& graph() const { return graph_; }
  const agent::AgentWorld& beliefs() const { return beliefs_; }
  agent::RoadKnowledge& roads() { return roads_; }
  const agent::RoadKnowledge& roads() const { return roads_; }
  const MoveLimits& limits() const { return limits_; }
  const std::vector<EntityId>& refuges() const { return refuges_; }
  const std::vector<EntityId>& refill_points() const { return refill_points_; }  ///< refuges and hydrants

  bool in_range(EntityId building) const;
  /// On a refuge, or on a hydrant not counted held.
  bool at_refill_point() const;
  bool is_hydrant(EntityId area) const;
  /// Counts `hydrant` held by another brigade (it fills only the lowest id on it, rcrs-model.md
  /// 1.9) through `until_cycle`: no refill point meanwhile.
  void hold_hydrant(EntityId hydrant, int until_cycle) { held_[hydrant] = until_cycle; }
  /// Toward `goal` over the roads believed open; a rest when there, no_path when none reaches it.
  Decision go_to(Plan plan, EntityId goal, EntityId target) const;
  /// Toward the nearest of `goals`; a rest when at one of them.
  Decision go_to_nearest(Plan plan, const std::vector<EntityId>& goals) const;
  /// The most water it may put on `target` this cycle: min(max-sum, tank).
  Decision shoot(Plan plan, EntityId target) const;
  /// Toward the nearest refuge it can reach, else the nearest hydrant not counted held.
  Decision go_refill() const;
  /// Roads whose centre is within extinguishing range of the building: where to stand.
  std::vector<EntityId> roads_in_range(EntityId building) const;
  std::vector<EntityId> roads_within(EntityId building, int mm) const;
  /// Instead of `decision` (a shot at a building it cannot see): toward the nearest road from
  /// which it would see the target; a rest (no_path) when none can be reached.
  Decision look_closer(const Decision& decision) const;
  /// The nearest known fire by hops (in range counts as zero), infernos last if so limited.
  std::optional<EntityId> nearest_fire(const std::vector<int>& hops) const;
  /// The nearest of the fires `take` accepts, asking it of the `tries` nearest only (take may
  /// be dear: FAIS's search counts brigades nearer each fire).
  std::optional<EntityId> nearest_fire(const std::vector<int>& hops, const std::function<bool(EntityId)>& take, std::size_t tries) const;
  /// Explore systematically: the nearest building it has no news of, else the oldest news.
  std::optional<EntityId> wander_goal(const std::vector<int>& hops) const;

private:
  int fire_key(EntityId fire, int hops) const;  ///< nearest_fire's order: in range 0, else hops; infernos last
  bool held(EntityId area) const;
  std::vector<EntityId> free_refill_points() const;
  const World& world_;
  const RoadGraph& graph_;
  const agent::AgentWorld& beliefs_;
  agent::RoadKnowledge& roads_;
  MoveLimits limits_;
  std::vector<EntityId> refuges_;
  std::vector<EntityId> refill_points_;
  std::map<EntityId, int> held_;  ///< hydrant -> last cycle it counts held
};

}  // namespace fais::brigade
