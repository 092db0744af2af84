#pragma once
// Between the agent core (DDS-free) and the kernel's topics, for every FAIS agent process
// (brigades and the station): kernel/sense as an agent::Sense, and records said within the map's
// channels (comms.cfg): voice within messages.max x messages.size, the first radio channel within
// the agent's share of its bandwidth (per channel per cycle, shared by the whole team).

#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/agent/codec.hpp"
#include "fais/core/config.hpp"
#include "fais/msg/agent.h"
#include "fais/msg/kernel.h"

namespace fais::agent {

/// kernel/sense as the agent core sees it.
Sense from_wire(const msg::AgentSense& sense);

/// Where and how much an agent may say per cycle.
struct Voice {
  int channel = -1;  ///< -1: none
  ChannelBudget budget;
};
struct Channels {
  Voice voice;  ///< the first voice channel
  Voice radio;  ///< the first radio channel, subscribed to; its budget the agent's share of the bandwidth
};
/// From the map's comms config: this agent's share is `share` of the first radio channel's
/// bandwidth (e.g. 1 / team size).
Channels channels_from(const Config& config, double share);

/// One agent's share of the radio bandwidth. Without a running station every agent of the
/// scenario's team gets the same (1 / team size); a running station keeps
/// `fais.station.radio-share` of it (default 0.25) for its missions and the brigades share the rest.
double radio_share(const Config& config, const World& world, bool station_running, bool is_station);

/// A command that does nothing yet (rest), from `me` in `cycle`.
msg::AgentCommand rest_command(EntityId me, int cycle, const char* sender);

/// Says `records` (most useful first) in `command`: on radio first (the whole team hears it),
/// what does not fit by voice; `subscribe` asks for the radio channel. Returns the indices of the
/// records that fit nowhere.
std::vector<std::size_t> say(msg::AgentCommand& command, const std::vector<Record>& records, const Channels& channels, bool subscribe);

}  // namespace fais::agent
