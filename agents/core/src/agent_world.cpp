#include "fais/agent/agent_world.hpp"

namespace fais::agent {

AgentWorld::AgentWorld(const World& world, EntityId me) : world_(world), me_(me) {
  self_.id = me;
  for (const AgentStart& a : world.scenario.agents) {
    if (a.kind == AgentKind::kFireStation) stations_.insert(a.id);
  }
}

const BuildingBelief* AgentWorld::building(EntityId id) const {
  const auto it = buildings_.find(id);
  return it == buildings_.end() ? nullptr : &it->second;
}

const std::vector<EntityId>& AgentWorld::fires() const {
  // Asked several times a cycle (the layers, the planner, the feedback): listed once per change.
  if (fires_stale_) {
    fires_.clear();
    for (const auto& [id, b] : buildings_) {
      if (is_burning(b.fieryness)) fires_.push_back(id);
    }
    fires_stale_ = false;
  }
  return fires_;
}

void AgentWorld::update(const Sense& sense) {
  cycle_ = sense.cycle;
  self_ = sense.self;
  news_.clear();
  for (const SeenBuilding& seen : sense.buildings) {
    if (world_.map.building(seen.id) == nullptr) continue;
    fires_stale_ = true;
    BuildingBelief& b = buildings_[seen.id];
    if (b.seen_cycle < 0 || b.fieryness != seen.fieryness) {
      news_.emplace_back(FireReport{seen.id, seen.fieryness, static_cast<int>(seen.temperature_c + 0.5), sense.cycle});
    }
    b = BuildingBelief{seen.fieryness, seen.temperature_c, sense.cycle, true, b.heard_cycle};
  }
  std::set<EntityId> closed_now;
  for (const SeenBlockade& blockade : sense.blockades) {
    if (world_.map.road(blockade.road) == nullptr) continue;
    closed_now.insert(blockade.road);
    RoadBelief& r = roads_[blockade.road];
    if (r.state != RoadState::kClosed) news_.emplace_back(RoadReport{blockade.road, RoadState::kClosed, sense.cycle});
    r = RoadBelief{RoadState::kClosed, sense.cycle};
  }
  // Standing on a road it believed closed: it is open now (the scenario opened it).
  if (auto it = roads_.find(self_.position); it != roads_.end() && it->second.state != RoadState::kOpen && !closed_now.contains(self_.position)) {
    it->second = RoadBelief{RoadState::kOpen, sense.cycle};
    news_.emplace_back(RoadReport{self_.position, RoadState::kOpen, sense.cycle});
  }
  for (const HeardMessage& h : sense.heard) {
    if (h.from == me_) continue;  // its own voice comes back to it
    const Decoded d = decode(h.payload);
    if (!d.ok()) {
      ++dropped_;
      continue;
    }
    ++decoded_;
    if (stations_.contains(h.from)) station_heard_cycle_ = sense.cycle;
    for (const Record& r : d.records) apply(r, h.from);
  }
}

void AgentWorld::apply(const Record& record, EntityId from) {
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, FireReport>) {
          if (world_.map.building(r.building) == nullptr) return;
          fires_stale_ = true;
          BuildingBelief& b = buildings_[r.building];
          // Only newer news replaces: what this agent saw itself in the same cycle wins.
          if (r.seen_cycle > b.seen_cycle) b = BuildingBelief{r.fieryness, static_cast<double>(r.temperature_c), r.seen_cycle, false, b.heard_cycle};
          if (from != me_) b.heard_cycle = cycle_;
        } else if constexpr (std::is_same_v<T, RoadReport>) {
          if (world_.map.road(r.road) == nullptr) return;
          RoadBelief& b = roads_[r.road];
          if (r.seen_cycle > b.seen_cycle) b = RoadBelief{r.state, r.seen_cycle};
        } else if constexpr (std::is_same_v<T, AgentReport>) {
          auto& known = agents_[r.agent];
          if (r.cycle >= known.cycle) known = r;
        } else {
          (void)from;
          if (r.brigade == me_) mission_ = r;  // the station's latest word replaces the last
        }
      },
      record);
}

}  // namespace fais::agent
