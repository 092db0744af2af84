#include "fais/viewer/live_state.hpp"

#include <algorithm>
#include <utility>

#include "fais/viewer/replay.hpp"

namespace fais::viewer {
using nlohmann::json;

LiveState::LiveState(World world, int domain) : world_(std::move(world)), domain_(domain), map_(map_json(world_.map)) {
  for (const AgentStart& a : world_.scenario.agents) scenario_agents_.insert(a.id);
}

void LiveState::add(const LiveDelta& delta) {
  if (newest() && delta.cycle <= *newest()) return;  // a cycle shown already (or older)
  pending_[delta.cycle].delta = delta;
  publish_ready();
}

void LiveState::add(const LiveScore& score) {
  if (newest() && score.cycle <= *newest()) return;
  pending_[score.cycle].score = score;
  publish_ready();
}

void LiveState::set_last_cycle(int last_cycle) { last_cycle_ = last_cycle; }
void LiveState::set_ended() { ended_ = true; }
void LiveState::set_controlled(EntityId agent) { controlled_.insert(agent); }

std::optional<int> LiveState::newest() const {
  if (shown_.empty()) return std::nullopt;
  return shown_.back().cycle;
}

std::vector<int> LiveState::cycles() const {
  std::vector<int> out;
  for (const Shown& s : shown_) out.push_back(s.cycle);
  return out;
}

std::map<EntityId, int> LiveState::fieryness_at(int cycle) const {
  std::map<EntityId, int> out;
  for (const Shown& s : shown_) {
    if (s.cycle > cycle) break;
    for (const LiveBuilding& b : s.fieryness) out[b.id] = b.fieryness;
  }
  return out;
}

void LiveState::publish_ready() {
  const auto complete = [](const auto& entry) { return entry.second.delta && entry.second.score; };
  while (!pending_.empty()) {
    auto head = pending_.begin();
    if (complete(*head)) {
      publish(head->first, head->second);
      pending_.erase(head);
      continue;
    }
    const auto later_complete = std::count_if(std::next(head), pending_.end(), complete);
    if (later_complete == 0) return;
    if (shown_.empty()) {
      // Joined between a cycle's two samples (or matched one writer first): nothing to wait for.
      pending_.erase(head);
      continue;
    }
    if (later_complete < kGiveUpAfter) return;  // the missing sample may still be on its way
    if (head->second.delta) publish(head->first, head->second);  // score null
    pending_.erase(head);
  }
}

void LiveState::publish(int cycle, const Pending& pending) {
  Shown shown;
  shown.cycle = cycle;
  if (pending.score) {
    shown.score = pending.score->building_damage_score;
    shown.on_fire = pending.score->buildings_on_fire;
  }
  if (pending.delta) {
    // As replay_json: temperature-only changes are left out, the page colours by fieryness.
    for (const LiveBuilding& b : pending.delta->buildings) {
      auto [it, added] = fieryness_.try_emplace(b.id, 0);
      if (!added && it->second == b.fieryness) continue;
      if (added && b.fieryness == 0) continue;
      it->second = b.fieryness;
      shown.fieryness.push_back(b);
    }
    for (const LiveAgent& a : pending.delta->agents) {
      if (scenario_agents_.contains(a.id)) shown.agents.push_back(a);  // else nothing to draw it as
    }
  }
  shown_.push_back(std::move(shown));
}

json LiveState::status_json() const {
  const auto opt = [](const std::optional<int>& v) { return v ? json(*v) : json(); };
  const bool any = !shown_.empty();
  return {{"state", ended_ ? "ended" : shown_.empty() ? "waiting" : "running"},
          {"newest", opt(newest())},
          {"first", any ? json(shown_.front().cycle) : json()},
          {"last_cycle", opt(last_cycle_)},
          {"joined_late", any && shown_.front().cycle > 1},
          {"domain", domain_}};
}

json LiveState::since(int cycle) const {
  json cycles = json::array(), scores = json::array(), on_fire = json::array(), fieryness = json::array(), states = json::array();
  auto it = std::upper_bound(shown_.begin(), shown_.end(), cycle, [](int c, const Shown& s) { return c < s.cycle; });
  for (; it != shown_.end(); ++it) {
    cycles.push_back(it->cycle);
    scores.push_back(it->score ? json(*it->score) : json());
    on_fire.push_back(it->on_fire);
    for (const LiveBuilding& b : it->fieryness) fieryness.push_back({it->cycle, b.id, b.fieryness});
    for (const LiveAgent& a : it->agents) states.push_back({it->cycle, a.id, a.x, a.y, a.water_l, a.hp, a.hp > 0 ? "" : "dead"});
  }
  return {{"cycles", std::move(cycles)}, {"scores", std::move(scores)},  {"on_fire", std::move(on_fire)},
          {"fieryness", std::move(fieryness)}, {"states", std::move(states)}, {"controlled", controlled_},
          {"live", status_json()}};
}

json LiveState::run_json() const {
  const Map& map = world_.map;
  json out = map_;  // built once: the map does not change during a run
  out["run"] = {{"folder", ""},
                {"map", map.name},
                {"seed", world_.seed},
                {"team", ""},
                {"status", ended_ ? "live, ended" : "live"},
                {"cycles", shown_.size()},
                {"live", true},
                {"domain", domain_}};
  out["closures"] = json::array();
  json increments = since(-1);
  std::map<EntityId, json> agents;
  for (const AgentStart& a : world_.scenario.agents) agents[a.id] = agent_json(a, controlled_.contains(a.id));
  for (const json& s : increments["states"]) {
    // [cycle, agent, x, y, water, hp, status] -> the replay's per-agent [cycle, x, y, water, hp, status]
    agents.at(s[1].get<EntityId>())["states"].push_back({s[0], s[2], s[3], s[4], s[5], s[6]});
  }
  json agent_list = json::array();
  for (auto& [id, a] : agents) agent_list.push_back(std::move(a));
  out["agents"] = std::move(agent_list);
  for (const char* key : {"cycles", "scores", "on_fire", "fieryness", "live"}) out[key] = std::move(increments[key]);
  return out;
}

}  // namespace fais::viewer
