#include "fais/brigade/fais_policy.hpp"

#include <algorithm>

#include "fais/brigade/core_rules.hpp"

namespace fais::brigade {

FaisPolicy::FaisPolicy(Moves& moves, EntityId me, const BrigadeConfig& config)
    : moves_(moves),
      me_(me),
      config_(config),
      has_station_(moves.world().scenario.count(AgentKind::kFireStation) > 0),
      collisions_(config.collision) {
  if (config_.local_assignment) {
    // The exact min-cost flow (the planner's default solver): the LP's optimum, ~20x faster.
    planner_.emplace(moves.world(), moves.graph(), moves.beliefs(), moves.roads(), me, config_.local_missions);
  }
  if (config_.search.on) search_.emplace(moves.world(), me, config_.search);
}

std::optional<agent::Mission> FaisPolicy::mission() const {
  if (!station_absent_ || !planner_) return beliefs().mission();
  const auto it = planner_->missions().find(me_);
  if (it == planner_->missions().end()) return std::nullopt;
  return it->second;
}

Decision FaisPolicy::decide(const agent::Sense& sense, Moves&) {
  const int cycle = sense.cycle;
  if (planner_) {
    // The station is absent when the scenario has none, or nothing from it decoded lately.
    const int heard = beliefs().station_heard_cycle();
    station_absent_ = !has_station_ || (heard < 0 ? cycle > config_.station_silence_cycles : cycle - heard > config_.station_silence_cycles);
    // Its own assignment only when it may need a mission (none still in time when the cycle
    // began): the rest of the time it just listens.
    const auto mine = planner_->missions().find(me_);
    const bool busy = mine != planner_->missions().end() && cycle <= mine->second.until_cycle;
    planner_->observe();
    if (station_absent_ && !busy) planner_->plan();
  }
  if (config_.collision_detection) {
    if (const auto hit = collisions_.observe(last_path_, beliefs().self().position, cycle)) moves_.roads().block_edge(hit->from, hit->to, hit->until);
  }

  if (config_.hydrant_held_cycles > 0) watch_hydrant(cycle);

  Decision decision = choose();
  CoreRuleContext context{*this, decision};
  for (const CoreRule& rule : core_rules()) {
    if (config_.rules_off.contains(std::string(rule.name))) continue;
    if (rule.applies(context)) {
      rule.apply(context);
      decision.rules.emplace_back(rule.name);
      ++rule_counts_[std::string(rule.name)];
    }
  }
  last_path_ = decision.action == Decision::Action::kMove ? decision.path : std::vector<EntityId>{};
  last_shot_ = decision.action == Decision::Action::kExtinguish ? decision.target : kNoEntity;
  refilled_last_ = decision.action == Decision::Action::kRest && decision.plan == Plan::kRefill;
  return decision;
}

void FaisPolicy::watch_hydrant(int cycle) {
  // Only the lowest-id brigade on a hydrant fills (rcrs-model.md 1.9), from the cycle after it
  // arrives: two rests there with no rise mean another holds it.
  const agent::BodyState& self = beliefs().self();
  if (!refilled_last_ || !moves_.is_hydrant(self.position)) {
    hydrant_watch_ = {self.position, self.water_l, 0};
    return;
  }
  const bool same = hydrant_watch_.area == self.position && self.water_l <= hydrant_watch_.water_l;
  hydrant_watch_ = {self.position, self.water_l, same ? hydrant_watch_.stalled + 1 : 0};
  if (hydrant_watch_.stalled >= 2) {
    moves_.hold_hydrant(self.position, cycle + config_.hydrant_held_cycles);
    hydrant_watch_.stalled = 0;
  }
}

Decision FaisPolicy::choose() {
  const agent::BodyState& self = beliefs().self();
  // Heuristic layer first: its pre-emptions leave no other plan.
  BrigadeState state;
  state.hp = self.hp;
  state.damage = self.damage;
  state.water_l = self.water_l;
  state.tank_max_l = config_.tank_max_l;
  state.at_refill_point = moves_.at_refill_point();
  state.at_hydrant = state.at_refill_point && moves_.is_hydrant(self.position);
  switch (urge_of(state, config_.urges)) {
    case Urge::kRefugeForInjury:
      return moves_.go_to_nearest(Plan::kRefuge, moves_.refuges());
    case Urge::kRefill: {
      if (state.at_refill_point) return moves_.go_to_nearest(Plan::kRefill, moves_.refill_points());  // stays: rest
      return moves_.go_refill();
    }
    case Urge::kNone:
      break;
  }

  // Decision layer: the station's advice while it lasts, else its own choice.
  const auto mission = this->mission();
  std::optional<EntityId> target;
  Plan plan = Plan::kOwnFire;
  EntityId stand = kNoEntity;
  if (mission && mission != dropped_ && beliefs().cycle() <= mission->until_cycle && moves_.world().map.building(mission->target) != nullptr) {
    target = mission->target;
    stand = mission->stand;
    plan = Plan::kMission;
  }
  const auto hops = moves_.roads().hops_from(self.position, beliefs().cycle());
  // Only the nearest few fires are asked: a fire farther than these has its own nearer brigades.
  constexpr std::size_t kFiresAsked = 20;
  const auto draws_me = [&](EntityId fire) {
    const int brigades = config_.search.per_fire_need && planner_ ? std::max(config_.search.per_fire, planner_->need_of(fire)) : 0;
    return search_->draws_me(beliefs(), fire, brigades);
  };
  if (target && config_.local_yield && station_absent_ && planner_ && search_) {
    // Its own mission gives way to a fire it may take that is in range or nearer than the mission's.
    const auto hops_to = [&](EntityId b) -> int {
      const auto n = moves_.graph().node_of(b);
      return n ? hops[*n] : -1;
    };
    const int mission_hops = hops_to(*target);
    const auto nearer = moves_.nearest_fire(
        hops,
        [&](EntityId fire) {
          if (fire == *target) return false;
          if (moves_.in_range(fire)) return true;
          const int h = hops_to(fire);
          return h >= 0 && (mission_hops < 0 || h < mission_hops) && draws_me(fire);
        },
        kFiresAsked);
    if (nearer) {
      target = nearer;
      stand = kNoEntity;
      plan = Plan::kOwnFire;
    }
  }
  if (!target && search_) {
    // Searching (fire_search.hpp): a fire in range, or one that draws it; else look around.
    target = moves_.nearest_fire(hops, [&](EntityId fire) { return moves_.in_range(fire) || draws_me(fire); }, kFiresAsked);
    if (!target) {
      if (const auto goal = search_->goal(beliefs(), moves_.graph(), hops)) return moves_.go_to(Plan::kWander, *goal, kNoEntity);
    }
  }
  if (!target) target = moves_.nearest_fire(hops);
  if (target) {
    const agent::BuildingBelief* belief = beliefs().building(*target);
    const bool burning = belief != nullptr && is_burning(belief->fieryness);
    if (burning && moves_.in_range(*target) && self.water_l > 0) return moves_.shoot(plan, *target);
    // Toward it: to where the station said to stand, else to the nearest road within range of
    // it (spraying works from outside; burning buildings are no place to stand).
    if (stand != kNoEntity) return moves_.go_to(plan, stand, *target);
    // Not where it stands: it is out of range here (agents stop at an area's centre, where they
    // arrive, but may stand anywhere on an area they were placed or stopped in).
    std::vector<EntityId> stands = moves_.roads_in_range(*target);
    std::erase(stands, self.position);
    Decision d = moves_.go_to_nearest(plan, stands);
    if (config_.stand_in_sight && config_.sight_range_mm < config_.extinguish_range_mm) {
      std::vector<EntityId> in_sight = moves_.roads_within(*target, config_.sight_range_mm);
      std::erase(in_sight, self.position);
      Decision seeing = moves_.go_to_nearest(plan, in_sight);
      const bool near_enough = config_.stand_in_sight_slack < 0 || d.action != Decision::Action::kMove ||
                               seeing.path.size() <= d.path.size() + static_cast<std::size_t>(config_.stand_in_sight_slack);
      if (seeing.action == Decision::Action::kMove && near_enough) d = std::move(seeing);
    }
    d.target = *target;
    return d;
  }
  if (!beliefs().fires().empty()) {
    // Fires known, none reachable: trapped (the core layer decides).
    Decision d;
    d.plan = Plan::kOwnFire;
    d.no_path = true;
    return d;
  }
  if (const auto goal = moves_.wander_goal(hops)) return moves_.go_to(Plan::kWander, *goal, kNoEntity);
  Decision d;
  d.plan = Plan::kWander;
  d.no_path = !moves_.world().map.buildings.empty();  // nothing left to explore that it can reach
  return d;
}

}  // namespace fais::brigade
