#pragma once
// The FAIS brigade over DDS: each of its senses (kernel/sense) becomes an agent::Sense for the
// DDS-free Brigade, and each Decision an agent/command, with the brigade's feedback packed into
// the map's channels (comms.cfg): voice within messages.max x messages.size, the first radio
// channel within its share of the bandwidth (per channel per cycle, shared by the whole team).

#include <map>
#include <string>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/agent/codec.hpp"
#include "fais/brigade/brigade.hpp"
#include "fais/core/config.hpp"
#include "fais/msg/agent.h"
#include "fais/msg/kernel.h"

namespace fais::brigade {

/// kernel/sense as the agent core sees it.
agent::Sense from_wire(const msg::AgentSense& sense);

/// Where and how much a brigade may say per cycle.
struct Voice {
  int channel = -1;  ///< -1: none
  agent::ChannelBudget budget;
};
struct Channels {
  Voice voice;  ///< the first voice channel
  Voice radio;  ///< the first radio channel, subscribed to; its budget a share of the bandwidth
};
/// From the map's comms config; `team_size` agents share a radio channel's bandwidth.
Channels channels_from(const Config& config, int team_size);

/// The command for `decision` in `cycle`, with `feedback` packed on the channels: the most
/// useful first on radio (the whole team hears it), and what is left on voice. `subscribe`: ask for the radio channel.
msg::AgentCommand to_command(EntityId me, int cycle, const Decision& decision, const std::vector<agent::Record>& feedback,
                             const Channels& channels, bool subscribe);

}  // namespace fais::brigade
