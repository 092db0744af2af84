#include "fais/viewer/live.hpp"

#include <utility>

#include "fais/core/error.hpp"
#include "fais/gis/world_subscriber.hpp"

namespace fais::viewer {

LiveDelta live_delta(const msg::WorldDelta& delta) {
  LiveDelta out;
  out.cycle = static_cast<int>(delta.header().cycle());
  for (const msg::BuildingState& b : delta.buildings()) out.buildings.push_back({b.id(), static_cast<int>(b.fieryness())});
  for (const msg::AgentState& a : delta.agents()) {
    out.agents.push_back({a.id(), a.location().x(), a.location().y(), a.water_l(), a.hp()});
  }
  return out;
}

LiveScore live_score(const msg::Score& score) {
  return {static_cast<int>(score.header().cycle()), score.building_damage_score(), static_cast<int>(score.buildings_on_fire())};
}

namespace {

transport::ParticipantOptions named(transport::ParticipantOptions options) {
  options.name = "fais_view";  // not a hub's or an agent's name: a tool's seat (participant.hpp)
  return options;
}

}  // namespace

LiveFeed::LiveFeed(const LiveOptions& options, const std::function<bool()>& keep_going)
    : participant_(named(options.participant)),
      deltas_(participant_, [this] { wakeup_.notify(); }),
      scores_(participant_, [this] { wakeup_.notify(); }),
      cycles_(participant_, [this] { wakeup_.notify(); }),
      replies_(participant_, [this] { wakeup_.notify(); }) {
  const int domain = participant_.domain();
  const std::string within = " within " + std::to_string(options.start_timeout.count()) + " s";
  World world;
  try {
    gis::ReceiveHooks hooks;
    hooks.keep_going = keep_going;
    world = gis::receive_world(participant_, transport::deadline_in(options.start_timeout), hooks);
  } catch (const TransportError& e) {
    bool gis_seen = false;
    for (const auto& w : participant_.discovered_writers()) gis_seen = gis_seen || w.topic.starts_with("gis/");
    if (!gis_seen) {
      throw InputError("no gis on domain " + std::to_string(domain) + within + " (is a run going? fais run prints its domain)");
    }
    throw InputError("the gis on domain " + std::to_string(domain) + " sent no whole map" + within + ": " + e.what());
  }
  map_name_ = world.map.name;
  buildings_ = world.map.buildings.size();
  state_.emplace(std::move(world), domain);
  thread_ = std::thread([this] { pump(); });
}

LiveFeed::~LiveFeed() {
  stop_ = true;
  wakeup_.notify();
  if (thread_.joinable()) thread_.join();
}

void LiveFeed::pump() {
  while (!stop_) {
    wakeup_.wait_until(transport::Clock::now() + std::chrono::milliseconds(200));
    // Take first, convert outside the lock, then apply: the HTTP thread waits only for the apply.
    std::vector<LiveDelta> deltas;
    for (const auto& d : deltas_.take()) deltas.push_back(live_delta(d));
    std::vector<LiveScore> scores;
    for (const auto& s : scores_.take()) scores.push_back(live_score(s));
    const auto cycles = cycles_.take();
    const auto replies = replies_.take();
    if (deltas.empty() && scores.empty() && cycles.empty() && replies.empty()) continue;
    std::lock_guard lock(mutex_);
    for (const auto& r : replies) {
      if (r.accepted()) state_->set_controlled(r.agent().id());
    }
    for (const auto& d : deltas) state_->add(d);
    for (const auto& s : scores) state_->add(s);
    for (const auto& c : cycles) {
      state_->set_last_cycle(static_cast<int>(c.last_cycle()));
      if (c.phase() == msg::CYCLE_PHASE_SHUTDOWN) state_->set_ended();
    }
  }
}

nlohmann::json LiveFeed::run_json() const {
  std::lock_guard lock(mutex_);
  return state_->run_json();
}

nlohmann::json LiveFeed::since(int cycle) const {
  std::lock_guard lock(mutex_);
  return state_->since(cycle);
}

}  // namespace fais::viewer
