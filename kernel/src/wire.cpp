#include "wire.hpp"

#include "fais/transport/world_codec.hpp"

namespace fais::kernel::wire {

namespace {
msg::Point point(Point p) { return transport::to_wire(p); }
}  // namespace

msg::Header header(int cycle, const std::string& sender) { return transport::make_header(cycle, sender); }

Command from_wire(const msg::AgentCommand& sample) {
  Command c;
  c.agent = sample.agent();
  c.cycle = static_cast<int>(sample.header().cycle());
  switch (sample.action()) {
    case msg::ACTION_KIND_REST: c.action = Action::kRest; break;
    case msg::ACTION_KIND_MOVE: c.action = Action::kMove; break;
    case msg::ACTION_KIND_EXTINGUISH: c.action = Action::kExtinguish; break;
    default: c.action = Action::kNone; break;
  }
  c.path = sample.path();
  if (sample.destination().x() != -1 || sample.destination().y() != -1) {
    c.destination = transport::from_wire(sample.destination());
  }
  c.target = sample.target();
  c.water_l = sample.water_l();
  for (const msg::Utterance& u : sample.say()) c.say.push_back(Command::Say{u.channel(), u.payload()});
  if (sample.change_subscription()) {
    std::vector<int> channels(sample.subscribe().begin(), sample.subscribe().end());
    c.subscribe = std::move(channels);
  }
  return c;
}

msg::AgentState agent_state(const AgentBody& body) {
  msg::AgentState s;
  s.id(body.id);
  s.kind(body.kind == AgentKind::kFireStation ? msg::AGENT_KIND_FIRE_STATION : msg::AGENT_KIND_FIRE_BRIGADE);
  s.position(body.area);
  s.location(point(body.location));
  s.hp(body.health.hp);
  s.damage(body.health.damage());
  s.buriedness(0);
  s.water_l(body.water_l);
  return s;
}

msg::AgentSense to_wire(const Sense& sense, const World& world, const std::string& sender) {
  msg::AgentSense out;
  out.header(header(sense.cycle, sender));
  out.agent(sense.self.id);
  out.self(agent_state(sense.self));
  for (const BuildingView& b : sense.buildings) {
    msg::BuildingSeen seen;
    seen.id(b.id);
    seen.fieryness(b.fieryness);
    seen.temperature_c(b.temperature_c);
    seen.brokenness(0);
    out.buildings().push_back(seen);
  }
  // A closed road is seen as one blockade covering the whole road (FAIS's stand-in for police
  // work: the scenario closures), with the road's outline.
  for (EntityId road : sense.closed_roads) {
    msg::BlockadeSeen blockade;
    blockade.id(road);
    blockade.road(road);
    const Area* area = world.map.area(road);
    blockade.repair_cost(area != nullptr ? static_cast<std::int32_t>(area->area_m2) : 0);
    if (area != nullptr) {
      for (Point p : area->apexes) blockade.apexes().push_back(point(p));
    }
    out.blockades().push_back(blockade);
  }
  for (const AgentBody& a : sense.agents) out.agents().push_back(agent_state(a));
  for (const Heard& h : sense.heard) {
    msg::Heard heard;
    heard.from(h.from);
    heard.channel(static_cast<std::int16_t>(h.channel));
    heard.payload(h.payload);
    out.heard().push_back(heard);
  }
  return out;
}

msg::SimCommands to_wire(const SimulatorCommands& commands, int cycle, const std::string& sender) {
  msg::SimCommands out;
  out.header(header(cycle, sender));
  for (const auto& e : commands.extinguish) {
    msg::AcceptedExtinguish x;
    x.agent(e.agent);
    x.target(e.target);
    x.water_l(e.water_l);
    out.extinguish().push_back(x);
  }
  for (const AgentBody& b : commands.brigades) {
    msg::AcceptedMove m;  // where each brigade stands after the cycle's moves: path = {area}
    m.agent(b.id);
    m.path({b.area});
    m.destination(point(b.location));
    out.moves().push_back(m);
  }
  return out;
}

void merge(const msg::SimUpdate& update, SimulatorUpdates& into) {
  for (const msg::BuildingState& b : update.buildings()) {
    into.buildings.push_back(BuildingUpdate{b.id(), static_cast<Fieryness>(b.fieryness() > 8 ? 8 : b.fieryness()), b.temperature_c()});
  }
  for (const msg::BrigadeWater& w : update.brigades()) into.water_l[w.agent()] = w.water_l();
  for (const msg::ExtinguishResult& x : update.extinguish()) {
    into.extinguish.push_back(ExtinguishCheck{x.agent(), x.target(), x.water_l(), x.accepted(), x.reason()});
  }
  for (const msg::IgnitionEvent& g : update.ignitions()) {
    const char* cause = "unknown";  // a simulator of a later IDL: recorded, not dropped
    switch (g.cause()) {
      case msg::IGNITION_SCENARIO: cause = "scenario"; break;
      case msg::IGNITION_RANDOM: cause = "random"; break;
      case msg::IGNITION_GAS_STATION: cause = "gas_station"; break;
      case msg::IGNITION_SPREAD: cause = "spread"; break;
    }
    into.ignitions.push_back(IgnitionReport{g.cycle(), g.building(), cause, g.source()});
  }
}

msg::KernelCycle cycle_message(int cycle, msg::CyclePhase phase, const KernelConfig& config, const std::string& sender) {
  msg::KernelCycle out;
  out.header(header(cycle, sender));
  out.phase(phase);
  out.think_time_ms(static_cast<std::uint32_t>(config.think_time_ms));
  out.last_cycle(static_cast<std::uint32_t>(config.timesteps));
  return out;
}

msg::WorldDelta delta(const CycleReport& report, const std::string& sender) {
  msg::WorldDelta out;
  out.header(header(report.cycle, sender));
  for (const BuildingView& b : report.changed_buildings) {
    msg::BuildingState s;
    s.id(b.id);
    s.fieryness(b.fieryness);
    s.temperature_c(b.temperature_c);
    out.buildings().push_back(s);
  }
  for (const AgentBody& a : report.agents) out.agents().push_back(agent_state(a));
  return out;
}

msg::Score score(const CycleReport& report, const std::string& sender) {
  msg::Score out;
  out.header(header(report.cycle, sender));
  out.building_damage_score(report.score.building_damage_score);
  out.burnt_ratio(report.score.burnt_ratio);
  out.buildings_on_fire(report.score.buildings_on_fire);
  out.buildings_burnt_out(report.score.buildings_burnt_out);
  return out;
}

}  // namespace fais::kernel::wire
