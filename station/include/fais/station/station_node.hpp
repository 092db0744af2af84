#pragma once
// The FAIS station over DDS: its senses (kernel/sense) become agent::Sense (agent/wire.hpp), and
// each cycle's missions are said on the radio within the station's share of the bandwidth. A
// station never moves: its command is a rest with messages.

#include <vector>

#include "fais/agent/codec.hpp"
#include "fais/agent/wire.hpp"
#include "fais/msg/agent.h"

namespace fais::station {

struct StationCommand {
  msg::AgentCommand command;
  std::vector<agent::Mission> unsent;  ///< missions that did not fit the budget
};

/// The station's command in `cycle`: `missions` said most valuable first, then the station's own
/// state (so brigades know it is there); `subscribe` asks for the radio channel.
StationCommand to_command(EntityId me, int cycle, const std::vector<agent::Mission>& missions, const agent::Channels& channels,
                          bool subscribe);

}  // namespace fais::station
