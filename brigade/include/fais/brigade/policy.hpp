#pragma once
// A brigade's decision layer, one per team (teams.hpp): given what the brigade believes and what
// it can do from where it stands (moves.hpp: the heuristic layer's options), choose this cycle's
// decision. Each team's is in its own file: FAIS's three layers (fais_policy.cpp), B0
// Sample-Nearest and B2's obeying brigade (sample_nearest.cpp), B3 MRL-Hull (mrl_hull_policy.cpp),
// and B-null (below: it never extinguishes). A new team's brigade is a Policy in its own file and
// a case in make_policy.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "fais/agent/agent_world.hpp"
#include "fais/brigade/moves.hpp"
#include "fais/teams/teams.hpp"

namespace fais::brigade {

struct BrigadeConfig;

/// The damage from which a baseline brigade rests at a refuge: the ADF sample's (and MRL's)
/// threshold, strategies.md 1.1 and 1.2; the FAIS brigade has its own urges (urges.hpp).
inline constexpr int kBaselineHurtDamage = 100;

class Policy {
public:
  virtual ~Policy() = default;
  /// This cycle's decision; the beliefs and road knowledge have taken this cycle's sense already.
  virtual Decision decide(const agent::Sense& sense, Moves& moves) = 0;
  /// How often each of its rules fired, by name (the brigade's report); none by default.
  virtual const std::map<std::string, int>& rule_counts() const;
  /// The mission it follows; by default the station's latest (the beliefs').
  virtual std::optional<agent::Mission> mission(const agent::AgentWorld& beliefs) const { return beliefs.mission(); }
  /// It plans its own missions this cycle (no station heard lately).
  virtual bool plans_alone() const { return false; }
};

/// B-null: brigades that never extinguish (the damage a scenario does by itself): it rests.
class NullPolicy final : public Policy {
public:
  Decision decide(const agent::Sense&, Moves&) override { return Decision{}; }
};

/// The decision layer of team policy `policy` for brigade `me`, over `moves` (and the beliefs and
/// road knowledge it reads), which must outlive it.
std::unique_ptr<Policy> make_policy(teams::BrigadePolicy policy, Moves& moves, EntityId me, const BrigadeConfig& config);

}  // namespace fais::brigade
