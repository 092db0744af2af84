#pragma once
// A brigade's decision layer, one per team (teams.hpp): given what the brigade believes and what
// it can do from where it stands (moves.hpp), choose this cycle's decision. FAIS's is the paper's
// decision layer under its core rules, inside Brigade; the baselines each have their own file:
// B0 Sample-Nearest and B2's obeying brigade (sample_nearest.cpp), B3 MRL-Hull
// (mrl_hull_policy.cpp), and B-null (below: it never extinguishes). A new team's brigade is a
// Policy in its own file and a case in make_policy.

#include <memory>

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
  /// This cycle's decision; the beliefs have taken this cycle's sense already.
  virtual Decision decide(const agent::Sense& sense, Moves& moves) = 0;
};

/// B-null: brigades that never extinguish (the damage a scenario does by itself): it rests.
class NullPolicy final : public Policy {
public:
  Decision decide(const agent::Sense&, Moves&) override { return Decision{}; }
};

/// The policy of a baseline team's brigade `me`; nullptr for teams::BrigadePolicy::kFais, whose
/// layers are Brigade's own.
std::unique_ptr<Policy> make_policy(teams::BrigadePolicy policy, const World& world, EntityId me, const BrigadeConfig& config);

}  // namespace fais::brigade
