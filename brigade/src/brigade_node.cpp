#include "fais/brigade/brigade_node.hpp"

#include <algorithm>

#include "fais/kernel/comms_model.hpp"

namespace fais::brigade {

namespace {

agent::BodyState body_of(const msg::AgentState& s) {
  agent::BodyState b;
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

agent::Sense from_wire(const msg::AgentSense& sense) {
  agent::Sense s;
  s.cycle = static_cast<int>(sense.header().cycle());
  s.self = body_of(sense.self());
  for (const auto& b : sense.buildings()) s.buildings.push_back({b.id(), b.fieryness(), b.temperature_c()});
  for (const auto& b : sense.blockades()) s.blockades.push_back({b.id(), b.road()});
  for (const auto& a : sense.agents()) s.agents.push_back(body_of(a));
  for (const auto& h : sense.heard()) s.heard.push_back({h.from(), h.channel(), h.payload()});
  return s;
}

Channels channels_from(const Config& config, int team_size) {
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
      const auto share = static_cast<std::size_t>(ch.bandwidth_bytes / std::max(1, team_size));
      out.radio.budget = {share, 1, share};
    }
  }
  return out;
}

msg::AgentCommand to_command(EntityId me, int cycle, const Decision& decision, const std::vector<agent::Record>& feedback,
                             const Channels& channels, bool subscribe) {
  msg::AgentCommand command;
  command.header().cycle(static_cast<std::uint32_t>(cycle));
  command.header().sender("brigade");
  command.agent(me);
  command.destination(msg::Point{});
  command.destination().x(-1);
  command.destination().y(-1);
  command.target(-1);
  switch (decision.action) {
    case Decision::Action::kMove:
      command.action(msg::ACTION_KIND_MOVE);
      command.path(decision.path);
      break;
    case Decision::Action::kExtinguish:
      command.action(msg::ACTION_KIND_EXTINGUISH);
      command.target(decision.target);
      command.water_l(decision.water_l);
      break;
    case Decision::Action::kRest:
      command.action(msg::ACTION_KIND_REST);
      break;
  }
  // Radio first: it reaches the whole team, voice only who is within range; what does not fit
  // the radio share goes by voice, still most useful first.
  std::vector<agent::Record> left = feedback;
  for (const Voice* channel : {&channels.radio, &channels.voice}) {
    if (channel->channel < 0 || left.empty()) continue;
    agent::Packed packed = agent::pack(left, channel->budget);
    for (auto& m : packed.messages) command.say().push_back(utterance(channel->channel, std::move(m)));
    std::vector<agent::Record> rest;
    for (const std::size_t i : packed.unsent) rest.push_back(left[i]);
    left = std::move(rest);
  }
  if (subscribe && channels.radio.channel >= 0) {
    command.change_subscription(true);
    command.subscribe({static_cast<std::int16_t>(channels.radio.channel)});
  }
  return command;
}

}  // namespace fais::brigade
