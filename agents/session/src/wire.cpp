#include "fais/agent/wire.hpp"

#include <algorithm>
#include <numeric>

#include "fais/kernel/comms_model.hpp"

namespace fais::agent {

namespace {

BodyState body_of(const msg::AgentState& s) {
  BodyState b;
  b.id = s.id();
  b.kind = s.kind() == msg::AGENT_KIND_FIRE_STATION ? AgentKind::kFireStation : AgentKind::kFireBrigade;
  b.position = s.position();
  b.location = Point{s.location().x(), s.location().y()};
  b.hp = s.hp();
  b.damage = s.damage();
  b.buriedness = s.buriedness();
  b.water_l = s.water_l();
  return b;
}

msg::Utterance utterance(int channel, std::vector<std::uint8_t> bytes) {
  msg::Utterance u;
  u.channel(static_cast<std::int16_t>(channel));
  u.payload(std::move(bytes));
  return u;
}

}  // namespace

Sense from_wire(const msg::AgentSense& sense) {
  Sense s;
  s.cycle = static_cast<int>(sense.header().cycle());
  s.self = body_of(sense.self());
  for (const auto& b : sense.buildings()) s.buildings.push_back({b.id(), b.fieryness(), b.temperature_c()});
  for (const auto& b : sense.blockades()) s.blockades.push_back({b.id(), b.road()});
  for (const auto& a : sense.agents()) s.agents.push_back(body_of(a));
  for (const auto& h : sense.heard()) s.heard.push_back({h.from(), h.channel(), h.payload()});
  return s;
}

Channels channels_from(const Config& config, double share) {
  Channels out;
  const kernel::CommsConfig comms = kernel::CommsConfig::from(config);
  for (std::size_t i = 0; i < comms.channels.size(); ++i) {
    const kernel::ChannelConfig& ch = comms.channels[i];
    if (ch.type == kernel::ChannelType::kVoice && out.voice.channel < 0) {
      out.voice.channel = static_cast<int>(i);
      out.voice.budget = {static_cast<std::size_t>(ch.max_message_bytes), static_cast<std::size_t>(ch.max_messages),
                          static_cast<std::size_t>(ch.max_message_bytes * ch.max_messages)};
    } else if (ch.type == kernel::ChannelType::kRadio && out.radio.channel < 0 && ch.bandwidth_bytes > 0) {
      out.radio.channel = static_cast<int>(i);
      const auto bytes = static_cast<std::size_t>(std::max(0.0, static_cast<double>(ch.bandwidth_bytes) * share));
      out.radio.budget = {bytes, 1, bytes};
    }
  }
  return out;
}

double radio_share(const Config& config, const World& world, bool station_running, bool is_station) {
  const double brigades = static_cast<double>(world.scenario.count(AgentKind::kFireBrigade));
  if (!station_running) return 1.0 / std::max(1.0, static_cast<double>(world.scenario.agents.size()));
  const double reserve = std::clamp(config.get_double("fais.station.radio-share", 0.25), 0.0, 1.0);
  return is_station ? reserve : (1.0 - reserve) / std::max(1.0, brigades);
}

msg::AgentCommand rest_command(EntityId me, int cycle, const char* sender) {
  msg::AgentCommand command;
  command.header().cycle(static_cast<std::uint32_t>(cycle));
  command.header().sender(sender);
  command.agent(me);
  command.destination(msg::Point{});
  command.destination().x(-1);
  command.destination().y(-1);
  command.target(-1);
  command.action(msg::ACTION_KIND_REST);
  return command;
}

std::vector<std::size_t> say(msg::AgentCommand& command, const std::vector<Record>& records, const Channels& channels, bool subscribe) {
  std::vector<std::size_t> left(records.size());
  std::iota(left.begin(), left.end(), std::size_t{0});
  for (const Voice* channel : {&channels.radio, &channels.voice}) {
    if (channel->channel < 0 || left.empty()) continue;
    std::vector<Record> these;
    for (const std::size_t i : left) these.push_back(records[i]);
    Packed packed = pack(these, channel->budget);
    for (auto& m : packed.messages) command.say().push_back(utterance(channel->channel, std::move(m)));
    std::vector<std::size_t> rest;
    for (const std::size_t i : packed.unsent) rest.push_back(left[i]);
    left = std::move(rest);
  }
  if (subscribe && channels.radio.channel >= 0) {
    command.change_subscription(true);
    command.subscribe({static_cast<std::int16_t>(channels.radio.channel)});
  }
  return left;
}

}  // namespace fais::agent
