#include "fais/kernel/kernel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/kernel/run_record.hpp"

namespace fais::kernel {

namespace {

const char* action_name(Action a) {
  switch (a) {
    case Action::kRest: return "rest";
    case Action::kMove: return "move";
    case Action::kExtinguish: return "extinguish";
    default: return "none";
  }
}

std::string describe(const Command& c) {
  std::ostringstream out;
  out << "cycle " << c.cycle;
  if (c.action == Action::kMove) {
    out << " path";
    for (EntityId id : c.path) out << ' ' << id;
    if (c.destination) out << " to " << c.destination->x << ',' << c.destination->y;
  } else if (c.action == Action::kExtinguish) {
    out << " target " << c.target << " water " << c.water_l;
  }
  if (!c.say.empty()) out << "; " << c.say.size() << " message(s)";
  return out.str();
}

/// The reason's kind, for counting: the text up to the first digit-bearing detail.
std::string reason_key(const std::string& reason) {
  const auto colon = reason.find(':');
  return colon == std::string::npos ? reason : reason.substr(0, colon);
}

}  // namespace

std::vector<RoadClosure> parse_closures(const Config& config) {
  // fais.traffic.closures: "<road>@<open cycle> ..." e.g. "2345@20 6789@45".
  std::vector<RoadClosure> out;
  const auto text = config.find("fais.traffic.closures");
  if (!text) return out;
  const auto at = config.origin("fais.traffic.closures");
  const std::string where = at ? at->file + ":" + std::to_string(at->line) + ": fais.traffic.closures: " : "fais.traffic.closures: ";
  std::istringstream in(*text);
  for (std::string item; in >> item;) {
    const auto sep = item.find('@');
    try {
      if (sep == std::string::npos) throw std::invalid_argument("no @");
      std::size_t used = 0;
      const int road = std::stoi(item.substr(0, sep), &used);
      if (used != sep) throw std::invalid_argument("road");
      const int cycle = std::stoi(item.substr(sep + 1), &used);
      if (used != item.size() - sep - 1 || cycle < 0) throw std::invalid_argument("cycle");
      out.push_back(RoadClosure{road, cycle});
    } catch (const std::exception&) {
      throw InputError(where + "'" + item + "' is not <road id>@<open cycle>");
    }
  }
  return out;
}

Kernel::Kernel(const World& world, const Config& config, const KernelConfig& kernel_config, std::uint64_t seed,
               std::vector<RoadClosure> closures, RunRecord* record)
    : world_(world), config_(kernel_config), sight_(world.map, PerceptionConfig::from(config)),
      comms_(CommsConfig::from(config), seed), traffic_(world.map, TrafficConfig::from(config), std::move(closures)),
      health_config_(HealthConfig::from(config)), score_config_(ScoreConfig::from(config)), record_(record),
      rng_(seed ^ 0x6b65726e656cULL) {  // "kernel": damage draws apart from the comms stream
  for (const AgentStart& start : world.scenario.agents) {
    AgentBody body;
    body.id = start.id;
    body.kind = start.kind;
    body.area = start.location;
    const Area* area = world.map.area(start.location);
    if (area == nullptr) throw InputError("scenario: agent " + std::to_string(start.id) + " stands on unknown area " + std::to_string(start.location));
    body.location = area->centroid;
    body.water_l = start.kind == AgentKind::kFireBrigade ? config_.initial_water_l : 0;
    agents_.push_back(body);
  }
  std::sort(agents_.begin(), agents_.end(), [](const AgentBody& a, const AgentBody& b) { return a.id < b.id; });
  fieryness_.assign(world.map.buildings.size(), 0);
  temperature_.assign(world.map.buildings.size(), 0.0);
  for (const Refuge& r : world.scenario.refuges) refuges_.insert(r.building);
  for (std::size_t i = 0; i < world.map.buildings.size(); ++i) building_index_[world.map.buildings[i].id] = i;
  if (record_ != nullptr) record_->begin_cycle(0);  // cycle 0: joins before the first cycle
}

Kernel::~Kernel() = default;

AgentBody* Kernel::find(EntityId id) {
  auto it = std::lower_bound(agents_.begin(), agents_.end(), id, [](const AgentBody& a, EntityId v) { return a.id < v; });
  return it != agents_.end() && it->id == id ? &*it : nullptr;
}

const AgentBody* Kernel::agent(EntityId id) const { return const_cast<Kernel*>(this)->find(id); }

Kernel::Connected Kernel::connect(AgentKind kind, EntityId wanted, const std::string& controller) {
  Connected result;
  const char* kind_name = kind == AgentKind::kFireStation ? "fire station" : "fire brigade";
  if (wanted != kNoEntity) {
    AgentBody* body = find(wanted);
    if (body == nullptr || body->kind != kind) {
      result.reason = "no " + std::string(kind_name) + " " + std::to_string(wanted) + " in the scenario";
    } else if (auto it = controller_.find(wanted); it != controller_.end() && it->second != controller) {
      result.reason = "agent " + std::to_string(wanted) + " is controlled by another process";
    } else {
      result.accepted = true;
      result.agent = wanted;
    }
  } else {
    for (const AgentBody& a : agents_) {
      if (a.kind == kind && !controller_.contains(a.id)) {
        result.accepted = true;
        result.agent = a.id;
        break;
      }
    }
    if (!result.accepted) result.reason = std::string("no free ") + kind_name + " left";
  }
  if (result.accepted) {
    const bool back = was_controlled_.contains(result.agent) && !controller_.contains(result.agent);
    controller_[result.agent] = controller;
    was_controlled_.insert(result.agent);
    find(result.agent)->status = "idle";
    // Event details leave out the controller: a DDS participant identity differs between two
    // runs of the same seed (the command table's sender column has it).
    record_event(back ? "rejoin" : "join", result.agent, kind_name);
  } else {
    record_event("refused", wanted, result.reason);
  }
  return result;
}

void Kernel::controller_lost(const std::string& controller) {
  for (auto it = controller_.begin(); it != controller_.end();) {
    if (it->second == controller) {
      record_event("leave", it->first, "its process is gone (DDS participant lost)");
      find(it->first)->status = "uncontrolled";
      it = controller_.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<EntityId> Kernel::uncontrolled() const {
  std::vector<EntityId> out;
  for (const AgentBody& a : agents_) {
    if (!controller_.contains(a.id)) out.push_back(a.id);
  }
  return out;
}

bool Kernel::is_controlled(EntityId agent) const { return controller_.contains(agent); }

void Kernel::record_event(const std::string& kind, EntityId subject, const std::string& detail) {
  if (record_ != nullptr && record_->open_cycle()) record_->add_event(EventRow{kind, subject, detail});
}

std::vector<Sense> Kernel::begin_cycle() {
  if (record_ != nullptr && record_->open_cycle()) record_->commit_cycle();
  ++cycle_;
  if (record_ != nullptr) record_->begin_cycle(cycle_);
  commands_.clear();
  answered_.clear();
  frozen_answered_.clear();
  late_ = 0;

  const PerceptionConfig& pc = sight_.config();
  std::vector<Sense> senses;
  for (const AgentBody& self : agents_) {
    if (!controller_.contains(self.id)) continue;
    Sense s;
    s.cycle = cycle_;
    s.self = self;
    for (EntityId id : sight_.visible_areas(self.location, self.area)) {
      if (auto b = building_index_.find(id); b != building_index_.end()) {
        s.buildings.push_back(BuildingView{id, fieryness_[b->second], temperature_[b->second]});
      } else if (traffic_.closed(id, cycle_)) {
        s.closed_roads.push_back(id);
      }
    }
    // Being stopped by a closed road is also how an agent learns of it.
    if (auto it = stopped_by_.find(self.id); it != stopped_by_.end() &&
        std::find(s.closed_roads.begin(), s.closed_roads.end(), it->second) == s.closed_roads.end()) {
      s.closed_roads.push_back(it->second);
    }
    for (const AgentBody& other : agents_) {
      if (other.id == self.id) continue;
      if (!sight_.sees_point(self.location, other.location, self.area)) continue;
      AgentBody seen = other;
      // Others' HP and damage are shown rounded (rcrs-model.md 3.4).
      seen.health.hp = round_reading(other.health.hp, pc.hp_precision);
      seen.health.fire_damage = round_reading(other.health.damage(), pc.damage_precision);
      seen.water_l = 0;
      s.agents.push_back(seen);
    }
    if (auto in = inbox_.find(self.id); in != inbox_.end()) s.heard = std::move(in->second);
    senses.push_back(std::move(s));
  }
  inbox_.clear();
  stopped_by_.clear();
  return senses;
}

Verdict Kernel::check(const Command& c, const std::string& controller, bool late) {
  // The server's filters, in its order (rcrs-model.md 3.1 step 5), after the identity checks
  // that a TCP connection made implicit.
  AgentBody* body = find(c.agent);
  if (body == nullptr) return {false, "unknown agent: " + std::to_string(c.agent)};
  auto owner = controller_.find(c.agent);
  if (owner == controller_.end() || owner->second != controller) {
    return {false, "not your agent: " + std::to_string(c.agent) + " is not controlled by this writer's process"};
  }
  if (late) {
    ++late_;
    return {false, "late: for cycle " + std::to_string(c.cycle) + ", after its deadline"};
  }
  if (c.cycle != cycle_) return {false, "wrong cycle: " + std::to_string(c.cycle) + " in cycle " + std::to_string(cycle_)};
  if (cycle_ < config_.ignore_until) {
    // Dropped, but the agent has answered: lockstep need not wait out the think time.
    frozen_answered_.insert(c.agent);
    return {false, "frozen: commands are ignored before cycle " + std::to_string(config_.ignore_until)};
  }
  if (!body->health.alive()) return {false, "dead agent: " + std::to_string(c.agent)};
  if (answered_.contains(c.agent)) return {false, "second command: agent " + std::to_string(c.agent) + " already acted in cycle " + std::to_string(cycle_)};
  answered_.insert(c.agent);
  if (c.action == Action::kMove) {
    if (body->centre()) return {false, "station cannot move: " + std::to_string(c.agent)};
    if (auto why = traffic_.check_path(body->area, c.path, c.destination)) return {false, "invalid path: " + *why};
  }
  if (c.action == Action::kExtinguish && body->centre()) return {false, "station cannot extinguish: " + std::to_string(c.agent)};
  return {true, {}};
}

Verdict Kernel::submit(const Command& command, const std::string& controller, bool late) {
  const bool first = !answered_.contains(command.agent);
  Verdict verdict = check(command, controller, late);
  record_command(command, controller, verdict);
  // Speech and subscriptions go with a command that passed the filters (a second command's are
  // dropped with it); an action that failed its own checks still lets the agent talk.
  const bool passed_filters = verdict.accepted || (first && answered_.contains(command.agent));
  if (!verdict.accepted) ++rejections_[reason_key(verdict.reason)];
  if (!passed_filters) return verdict;
  Command kept = command;
  if (!verdict.accepted) kept.action = Action::kNone;
  if (command.subscribe) {
    const AgentBody* body = find(command.agent);
    const SubscribeOutcome out = comms_.subscribe(command.agent, body->centre(), *command.subscribe);
    if (record_ != nullptr) {
      std::ostringstream channels;
      for (int ch : *command.subscribe) channels << ch << ' ';
      record_->add_command(CommandRow{command.agent, controller, "subscribe", channels.str(), out.fate == SubscribeFate::kAccepted,
                                      out.fate == SubscribeFate::kAccepted ? "" : std::string(to_string(out.fate))});
    }
    if (out.fate != SubscribeFate::kAccepted) ++rejections_[std::string(to_string(out.fate))];
  }
  commands_[command.agent] = std::move(kept);
  return verdict;
}

void Kernel::record_command(const Command& c, const std::string& controller, const Verdict& v) {
  if (record_ == nullptr) return;
  record_->add_command(CommandRow{c.agent, controller, action_name(c.action), describe(c), v.accepted, v.reason});
}

bool Kernel::all_answered() const {
  for (const auto& [id, controller] : controller_) {
    const AgentBody* body = agent(id);
    if (body->health.alive() && !answered_.contains(id) && !frozen_answered_.contains(id)) return false;
  }
  return true;
}

SimulatorCommands Kernel::simulator_commands() const {
  SimulatorCommands out;
  for (const auto& [id, c] : commands_) {
    if (c.action == Action::kExtinguish) out.extinguish.push_back({id, c.target, c.water_l});
  }
  for (const AgentBody& a : agents_) {
    if (a.kind == AgentKind::kFireBrigade) out.brigades.push_back(a);
  }
  return out;
}

CycleReport Kernel::end_cycle(const SimulatorUpdates& updates, const PhaseTimes& times) {
  const auto t0 = std::chrono::steady_clock::now();
  CycleReport report;
  report.cycle = cycle_;

  // 1. The simulators' changes (rcrs-model.md 3.1 step 7).
  for (const BuildingUpdate& u : updates.buildings) {
    auto it = building_index_.find(u.id);
    if (it == building_index_.end()) continue;
    if (fieryness_[it->second] == u.fieryness && temperature_[it->second] == u.temperature_c) continue;
    fieryness_[it->second] = u.fieryness;
    temperature_[it->second] = u.temperature_c;
    report.changed_buildings.push_back(BuildingView{u.id, u.fieryness, u.temperature_c});
  }
  for (const auto& [id, water] : updates.water_l) {
    if (AgentBody* b = find(id)) b->water_l = water;
  }
  for (const ExtinguishCheck& x : updates.extinguish) {
    if (!x.accepted) ++rejections_["extinguish " + x.reason];
    if (record_ != nullptr) {
      record_->add_command(CommandRow{x.agent, "firesim", "extinguish_check",
                                      "target " + std::to_string(x.target) + " water " + std::to_string(x.water_l),
                                      x.accepted, x.reason});
    }
  }
  if (record_ != nullptr) {
    for (const IgnitionReport& g : updates.ignitions) {
      // A cycle later than this one is a faulty simulator's; the record keeps what it said, at now.
      record_->add_ignition(std::clamp(g.cycle, 0, report.cycle), IgnitionRow{g.building, g.cause, g.source});
    }
  }

  // 2. Movement: every agent takes room; extinguishing and dead agents are immobile (traffic3).
  std::vector<MoveRequest> moves;
  std::vector<AgentPlacement> placements;
  for (AgentBody& a : agents_) {
    auto c = commands_.find(a.id);
    const bool extinguishing = c != commands_.end() && c->second.action == Action::kExtinguish;
    placements.push_back(AgentPlacement{a.id, a.area, a.location, a.health.alive() && !extinguishing && !a.centre()});
    if (c != commands_.end() && c->second.action == Action::kMove && a.health.alive()) {
      moves.push_back(MoveRequest{a.id, c->second.path, c->second.destination});
    }
  }
  const MoveOutcome moved = traffic_.step(cycle_, moves, placements);
  for (AgentBody& a : agents_) {
    auto c = commands_.find(a.id);
    if (!a.health.alive()) a.status = "dead";
    else if (!controller_.contains(a.id)) a.status = "uncontrolled";
    else if (c == commands_.end()) a.status = "idle";
    else if (c->second.action == Action::kExtinguish) a.status = "extinguishing";
    else if (c->second.action == Action::kRest) a.status = "resting";
    else a.status = c->second.action == Action::kMove ? "moving" : "idle";
    if (const MoveResult* r = moved.find(a.id)) {
      a.area = r->area;
      a.location = r->location;
      a.travelled_mm += static_cast<int>(std::lround(r->distance_mm));
      if (r->cause == StopCause::kClosed || r->cause == StopCause::kFull) a.status = "stopped";
      if (r->cause == StopCause::kClosed) stopped_by_[a.id] = r->blocking_road;
    }
  }

  // 3. Damage, in id order so the draws are reproducible (rcrs-model.md 6).
  for (AgentBody& a : agents_) {
    auto b = building_index_.find(a.area);
    const bool burning = b != building_index_.end() && on_fire(fieryness_[b->second]);
    step_health(a.health, burning, refuges_.contains(a.area), a.kind == AgentKind::kFireBrigade, health_config_, rng_);
    if (!a.health.alive()) a.status = "dead";
  }

  // 4. Speech of this cycle, heard in the next (rcrs-model.md 3.1: spoken at t, heard at t+1).
  std::vector<Utterance> utterances;
  for (const auto& [id, c] : commands_) {
    for (const Command::Say& say : c.say) utterances.push_back(Utterance{id, say.channel, say.payload});
  }
  // Only agents some process controls take part: an uncontrolled scenario agent is not in the
  // run (in the server every agent is controlled before the first cycle).
  std::vector<Speaker> speakers;
  for (const AgentBody& a : agents_) {
    if (controller_.contains(a.id)) speakers.push_back(Speaker{a.id, a.centre(), a.location});
  }
  const CycleOutcome spoken = comms_.process(cycle_, std::move(utterances), speakers);
  for (const Delivery& d : spoken.deliveries) {
    if (controller_.contains(d.receiver)) inbox_[d.receiver].push_back(Heard{d.sender, d.channel, d.payload});
  }
  std::vector<int> delivered(spoken.messages.size(), 0), lost(spoken.messages.size(), 0);
  for (const ReceiverRecord& r : spoken.receivers) (r.fate == OutputFate::kOutputFailure ? lost : delivered)[r.message]++;
  for (std::size_t i = 0; i < spoken.messages.size(); ++i) {
    const MessageRecord& m = spoken.messages[i];
    if (is_dropped(m.fate)) ++report.messages_dropped;
    else ++report.messages_delivered;
    if (record_ != nullptr) {
      record_->add_message(MessageRow{m.sender, m.channel, static_cast<int>(m.bytes), std::string(to_string(m.fate)),
                                      m.receivers, delivered[i], lost[i]});
    }
  }

  // 5. Score and record.
  report.score = score_cycle(world_.map, fieryness_, score_config_);
  for (const auto& [id, controller] : controller_) {
    const AgentBody* a = agent(id);
    if (!a->health.alive()) continue;
    if (answered_.contains(id)) ++report.answered;
    else ++report.idle;
  }
  report.late = late_;
  report.agents = agents_;
  if (record_ != nullptr) {
    CycleRow row;
    row.cycle = cycle_;
    row.building_damage_score = report.score.building_damage_score;
    row.burnt_ratio = report.score.burnt_ratio;
    row.buildings_on_fire = static_cast<int>(report.score.buildings_on_fire);
    row.buildings_burnt_out = static_cast<int>(report.score.buildings_burnt_out);
    row.agents_answered = report.answered;
    row.agents_idle = report.idle;
    row.commands_late = report.late;
    row.sense_ms = times.sense_ms;
    row.commands_ms = times.commands_ms;
    row.simulators_ms = times.simulators_ms;
    // The node's times stop where end_cycle starts; this merge is part of the cycle too.
    const double own_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    row.merge_ms = times.merge_ms + own_ms;
    row.total_ms = times.total_ms + own_ms;
    record_->add_cycle(row);
    for (const BuildingView& b : report.changed_buildings) record_->add_building_change(BuildingChangeRow{b.id, b.fieryness, b.temperature_c});
    for (const AgentBody& a : agents_) {
      record_->add_agent_state(AgentStateRow{a.id, a.area, a.location.x, a.location.y, a.health.hp, a.health.damage(), a.water_l, a.status});
    }
    record_->commit_cycle();
  }
  return report;
}

}  // namespace fais::kernel
