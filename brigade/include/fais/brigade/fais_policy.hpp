#pragma once
// The FAIS brigade's decision and core layers (paper, sections 4.2-4.3) over the heuristic
// layer's options (moves.hpp) and urges (urges.hpp):
//   - Heuristic layer: critical injury and water insufficiency pre-empt everything; collision
//     detection (collision_detector.hpp) removes an edge it seems stuck on.
//   - Decision layer: obey the station's mission while it lasts (with no station heard, its own
//     assignment: the station's mission planner over its own beliefs); without one, the nearest
//     fire it knows; with no fire known, wander: explore the city systematically.
//   - Core layer: a rule base (core_rules.hpp) that filters every decision for the special cases.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fais/brigade/brigade_config.hpp"
#include "fais/brigade/collision_detector.hpp"
#include "fais/brigade/fire_search.hpp"
#include "fais/brigade/policy.hpp"
#include "fais/station/mission_planner.hpp"

namespace fais::brigade {

class FaisPolicy final : public Policy {
public:
  /// `moves` (and the beliefs and roads it holds) must outlive the policy.
  FaisPolicy(Moves& moves, EntityId me, const BrigadeConfig& config);

  Decision decide(const agent::Sense& sense, Moves& moves) override;
  const std::map<std::string, int>& rule_counts() const override { return rule_counts_; }
  std::optional<agent::Mission> mission(const agent::AgentWorld&) const override { return mission(); }
  bool plans_alone() const override { return station_absent_; }

  // For the core rules (core_rules.cpp).
  /// The heuristic and decision layers' choice for the current beliefs, before the core rules.
  Decision choose();
  const agent::AgentWorld& beliefs() const { return moves_.beliefs(); }
  const BrigadeConfig& config() const { return config_; }
  /// Puts back every edge collision detection removed (they are guesses about jams).
  void forget_blocked_edges() { moves_.roads().forget_blocked_edges(); }
  /// Instead of `decision` (a shot at a building it cannot see): toward the nearest road from
  /// which it would see the target; a rest (no_path) when none can be reached.
  Decision look_closer(const Decision& decision) const { return moves_.look_closer(decision); }
  /// Ignores the current mission from now on (the target-out rule); a new mission is obeyed.
  void drop_mission() { dropped_ = mission(); }
  /// The mission it follows: the station's, or its own assignment's when the station is absent.
  std::optional<agent::Mission> mission() const;
  /// The building it sprayed last cycle (kNoEntity: it did not spray).
  EntityId last_shot() const { return last_shot_; }
  /// A shot at `target` of what it may spray, with `plan`.
  Decision shoot(Plan plan, EntityId target) const { return moves_.shoot(plan, target); }
  bool in_range(EntityId building) const { return moves_.in_range(building); }

private:
  Moves& moves_;
  EntityId me_;
  BrigadeConfig config_;
  bool has_station_;                 ///< the scenario has a fire station
  CollisionDetector collisions_;
  std::vector<EntityId> last_path_;  ///< the move sent last cycle
  EntityId last_shot_ = kNoEntity;   ///< the building sprayed last cycle
  std::map<std::string, int> rule_counts_;
  std::optional<agent::Mission> dropped_;  ///< a mission the core layer dropped
  /// The station's planner over its own beliefs and roads, run when there is no station.
  std::optional<station::MissionPlanner> planner_;
  std::optional<FireSearch> search_;  ///< with fais.brigade.search
  /// The hydrant it rests on to refill, and whether the tank rises there (hydrant-held-cycles).
  struct HydrantWatch {
    EntityId area = kNoEntity;
    int water_l = 0;
    int stalled = 0;  ///< cycles resting there with no rise
  } hydrant_watch_;
  bool refilled_last_ = false;  ///< last cycle's decision was a rest to refill
  void watch_hydrant(int cycle);
  bool station_absent_ = false;
};

}  // namespace fais::brigade
