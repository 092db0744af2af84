#include "fais/brigade/mrl_hull_policy.hpp"

#include <algorithm>

#include "fais/core/geometry.hpp"

namespace fais::brigade {

namespace {

/// Cycles its moves left it where it was before B3 counts itself stuck and sprays what is in
/// range (StuckFireBrigadeActionStrategy, strategies.md 1.2).
constexpr int kStuckCycles = 3;
/// At a hydrant B3 refills to min(this many full shots, 2/3 of the tank) (strategies.md 1.2).
constexpr int kHydrantShots = 3;

}  // namespace

MrlHullPolicy::MrlHullPolicy(const World& world, EntityId me, int extinguish_max_l, int extinguish_range_mm, MrlConfig config)
    : me_(me),
      mrl_(world, std::max(1, static_cast<int>(world.scenario.count(AgentKind::kFireBrigade))), extinguish_max_l, extinguish_range_mm, config) {}

Decision MrlHullPolicy::decide(const agent::Sense& sense, Moves& moves) {
  brigades_here_ = 0;
  for (const agent::BodyState& a : sense.agents) {
    if (a.id != me_ && a.kind == AgentKind::kFireBrigade && a.position == moves.beliefs().self().position) ++brigades_here_;
  }
  Decision decision = choose(moves);
  last_path_ = decision.path;
  return decision;
}

Decision MrlHullPolicy::choose(Moves& moves) {
  const agent::AgentWorld& beliefs = moves.beliefs();
  const MoveLimits& limits = moves.limits();
  const agent::BodyState& self = beliefs.self();
  const EntityId here = self.position;
  const bool at_refill = moves.at_refill_point();
  const bool at_refuge = std::find(moves.refuges().begin(), moves.refuges().end(), here) != moves.refuges().end();
  // The refill rate, learned from the tank (FireBrigadeActionStrategy learns it online).
  if (at_refill && last_position_ == here && last_water_l_ >= 0) refill_rate_l_ = std::max(refill_rate_l_, self.water_l - last_water_l_);
  stuck_cycles_ = !last_path_.empty() && last_position_ == here ? stuck_cycles_ + 1 : 0;
  last_position_ = here;
  last_water_l_ = self.water_l;

  // Hurt: to a refuge (moveToRefugeIfDamagedOrTankIsEmpty), as B0 does.
  if (self.damage >= kBaselineHurtDamage) {
    Decision d = moves.go_to_nearest(Plan::kRefuge, moves.refuges());
    if (!d.no_path) return d;
  }
  // Water: out only when the tank is empty; at a refuge until max(2/3 tank, tank + rate - n x rate)
  // (the refuge's output is shared by the n brigades there), at a hydrant min(3 shots, 2/3 tank).
  if (self.water_l <= 0) refilling_ = true;
  if (refilling_) {
    const int two_thirds = limits.tank_max_l * 2 / 3;
    const int enough = at_refuge ? std::min(limits.tank_max_l, std::max(two_thirds, limits.tank_max_l + refill_rate_l_ - brigades_here_ * refill_rate_l_))
                                 : std::min(kHydrantShots * limits.extinguish_max_l, two_thirds);
    if (at_refill && self.water_l >= enough) {
      refilling_ = false;
    } else if (at_refill) {
      Decision d;
      d.plan = Plan::kRefill;
      return d;
    } else {
      return moves.go_refill();
    }
  }
  // Stuck (StuckFireBrigadeActionStrategy): anything burning in range, heating before burning
  // before inferno, then the nearest.
  if (stuck_cycles_ >= kStuckCycles) {
    std::optional<EntityId> best;
    std::pair<int, double> best_key{0, 0};
    for (const EntityId fire : beliefs.fires()) {
      if (!moves.in_range(fire)) continue;
      const std::pair<int, double> key{beliefs.building(fire)->fieryness, distance_mm(self.location, moves.world().map.building(fire)->centroid)};
      if (!best || key < best_key) {
        best = fire;
        best_key = key;
      }
    }
    if (best) return moves.shoot(Plan::kOwnFire, *best);
  }
  if (const auto target = mrl_.choose_target(beliefs, self.location)) {
    if (moves.in_range(*target)) return moves.shoot(Plan::kOwnFire, *target);
    std::vector<EntityId> stands = moves.roads_in_range(*target);
    std::erase(stands, here);
    Decision d = moves.go_to_nearest(Plan::kOwnFire, stands);
    d.target = *target;
    return d;
  }
  const auto hops = moves.roads().hops_from(here, beliefs.cycle());
  if (const auto goal = moves.wander_goal(hops)) return moves.go_to(Plan::kWander, *goal, kNoEntity);
  Decision d;
  d.plan = Plan::kWander;
  return d;
}

}  // namespace fais::brigade
