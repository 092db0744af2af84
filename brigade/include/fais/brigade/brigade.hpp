#pragma once
// A fire brigade, DDS-free: each cycle a Sense goes in and a Decision comes out. It holds what
// every team's brigade has (its beliefs, its road knowledge, the heuristic layer's options in
// moves.hpp) and the team's decision layer, a Policy (policy.hpp): FAIS's three layers
// (fais_policy.hpp, paper, section 4) or a baseline's. It also says what it saw and does
// (feedback to the station, paper, section 4.1).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/agent/road_knowledge.hpp"
#include "fais/brigade/brigade_config.hpp"
#include "fais/brigade/moves.hpp"
#include "fais/brigade/policy.hpp"
#include "fais/core/road_graph.hpp"

namespace fais::brigade {

std::string_view to_string(Plan plan);

class Brigade {
public:
  /// `world` and `graph` (of world.map) must outlive the brigade.
  Brigade(const World& world, const RoadGraph& graph, EntityId me, BrigadeConfig config = {});
  // Its moves and policy hold references to its own beliefs and roads: it stays where it was made.
  Brigade(const Brigade&) = delete;
  Brigade& operator=(const Brigade&) = delete;

  Decision think(const agent::Sense& sense);

  const agent::AgentWorld& beliefs() const { return beliefs_; }
  const RoadKnowledge& roads() const { return roads_; }
  /// What the brigade should say this cycle, most useful first: what it saw that is news, then its
  /// own state (feedback to the station).
  std::vector<agent::Record> feedback(const Decision& decision);
  /// How often each core rule fired, by name (FAIS's; none for a baseline).
  const std::map<std::string, int>& rule_counts() const { return policy_->rule_counts(); }
  /// The mission it follows: the station's, or its own assignment's when the station is absent.
  std::optional<agent::Mission> mission() const { return policy_->mission(beliefs_); }
  /// It assigns itself this cycle (no station heard lately).
  bool station_absent() const { return policy_->plans_alone(); }
  const BrigadeConfig& config() const { return config_; }

private:
  EntityId me_;
  BrigadeConfig config_;
  agent::AgentWorld beliefs_;
  RoadKnowledge roads_;
  Moves moves_;                     ///< the heuristic layer's options, over beliefs_ and roads_
  std::unique_ptr<Policy> policy_;  ///< the team's decision layer
  std::optional<agent::Activity> last_said_activity_;  ///< feedback: what it said it did last
};

}  // namespace fais::brigade
