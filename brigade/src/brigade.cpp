#include "fais/brigade/brigade.hpp"

#include <algorithm>

namespace fais::brigade {

std::string_view to_string(Plan plan) {
  switch (plan) {
    case Plan::kRest:
      return "rest";
    case Plan::kRefuge:
      return "refuge";
    case Plan::kRefill:
      return "refill";
    case Plan::kMission:
      return "mission";
    case Plan::kOwnFire:
      return "own fire";
    case Plan::kWander:
      return "wander";
  }
  return "?";
}

namespace {

MoveLimits limits_of(const BrigadeConfig& config) {
  return {config.extinguish_max_l, config.extinguish_range_mm, config.tank_max_l, config.sight_range_mm, config.infernos_last};
}

}  // namespace

Brigade::Brigade(const World& world, const RoadGraph& graph, EntityId me, BrigadeConfig config)
    : me_(me),
      config_(config),
      beliefs_(world, me),
      roads_(graph, config.road_forget_cycles),
      moves_(world, graph, beliefs_, roads_, limits_of(config_)) {
  roads_.set_planner(config_.planner);
  policy_ = make_policy(config_.team, moves_, me, config_);
}

Decision Brigade::think(const agent::Sense& sense) {
  beliefs_.update(sense);
  roads_.follow(beliefs_);
  return policy_->decide(sense, moves_);
}

std::vector<agent::Record> Brigade::feedback(const Decision& decision) {
  std::vector<agent::Record> out = beliefs_.news();
  const agent::BodyState& self = beliefs_.self();
  agent::Activity activity = agent::Activity::kIdle;
  if (decision.action == Decision::Action::kExtinguish) activity = agent::Activity::kExtinguishing;
  else if (decision.plan == Plan::kRefill) activity = agent::Activity::kRefilling;
  else if (decision.plan == Plan::kRefuge) activity = agent::Activity::kToRefuge;
  else if (decision.action == Decision::Action::kMove) activity = agent::Activity::kMoving;
  if (decision.no_path) activity = agent::Activity::kTrapped;
  const bool due = beliefs_.cycle() % config_.feedback_interval == 0 || activity != last_said_activity_;
  if (!due) return out;  // news only
  last_said_activity_ = activity;
  out.emplace_back(agent::AgentReport{me_, self.position, self.water_l, self.hp, self.damage, activity, decision.target, beliefs_.cycle()});
  // Fires it sees burning now, again: news is said once, and a brigade out of earshot then (or a
  // message lost to noise) would never learn of them.
  for (const EntityId fire : beliefs_.fires()) {
    const agent::BuildingBelief* b = beliefs_.building(fire);
    if (!b->seen_by_me || b->seen_cycle != beliefs_.cycle()) continue;
    const agent::FireReport report{fire, b->fieryness, static_cast<int>(b->temperature_c + 0.5), b->seen_cycle};
    if (std::find(out.begin(), out.end(), agent::Record{report}) == out.end()) out.emplace_back(report);
  }
  if (config_.repeat_out) {
    constexpr int kHeardLately = 3;  // ADF: not if received in the last 3 cycles
    for (const auto& [id, b] : beliefs_.buildings()) {
      if (b.fieryness < 4 || b.fieryness > 7 || !b.seen_by_me || b.seen_cycle != beliefs_.cycle()) continue;
      if (b.heard_cycle >= 0 && beliefs_.cycle() - b.heard_cycle <= kHeardLately) continue;
      const agent::FireReport report{id, b.fieryness, static_cast<int>(b.temperature_c + 0.5), b.seen_cycle};
      if (std::find(out.begin(), out.end(), agent::Record{report}) == out.end()) out.emplace_back(report);
    }
  }
  if (config_.relay_fires_cycles > 0) {
    std::vector<agent::FireReport> relays;
    for (const EntityId fire : beliefs_.fires()) {
      const agent::BuildingBelief* b = beliefs_.building(fire);
      if (b->seen_by_me && b->seen_cycle == beliefs_.cycle()) continue;  // said above
      if (beliefs_.cycle() - b->seen_cycle > config_.relay_fires_cycles) continue;
      relays.push_back({fire, b->fieryness, static_cast<int>(b->temperature_c + 0.5), b->seen_cycle});
    }
    // Freshest first (the packer drops the tail that does not fit), then by building.
    std::sort(relays.begin(), relays.end(), [](const agent::FireReport& a, const agent::FireReport& b) {
      return a.seen_cycle != b.seen_cycle ? a.seen_cycle > b.seen_cycle : a.building < b.building;
    });
    out.insert(out.end(), relays.begin(), relays.end());
  }
  return out;
}
}  // namespace fais::brigade
