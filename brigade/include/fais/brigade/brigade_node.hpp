#pragma once
// The FAIS brigade over DDS: each of its senses (kernel/sense) becomes an agent::Sense for the
// DDS-free Brigade (agent::from_wire), and each Decision an agent/command, with the brigade's
// feedback said within its share of the map's channels (agent/wire.hpp).

#include <vector>

#include "fais/agent/codec.hpp"
#include "fais/agent/wire.hpp"
#include "fais/brigade/brigade.hpp"
#include "fais/msg/agent.h"

namespace fais::brigade {

using agent::Channels;

/// The command for `decision` in `cycle`, with `feedback` said on the channels: the most useful
/// first on radio (the whole team hears it), and what is left on voice. `subscribe`: ask for the radio channel.
msg::AgentCommand to_command(EntityId me, int cycle, const Decision& decision, const std::vector<agent::Record>& feedback,
                             const Channels& channels, bool subscribe);

}  // namespace fais::brigade
