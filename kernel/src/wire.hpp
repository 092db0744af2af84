#pragma once
// Private to the kernel node: the kernel core's types to and from their wire types.

#include "fais/kernel/kernel.hpp"
#include "fais/msg/agent.h"
#include "fais/msg/fire.h"
#include "fais/msg/kernel.h"

namespace fais::kernel::wire {

msg::Header header(int cycle, const std::string& sender);
Command from_wire(const msg::AgentCommand& sample);
msg::AgentSense to_wire(const Sense& sense, const World& world, const std::string& sender);
msg::SimCommands to_wire(const SimulatorCommands& commands, int cycle, const std::string& sender);
void merge(const msg::SimUpdate& update, SimulatorUpdates& into);
msg::KernelCycle cycle_message(int cycle, msg::CyclePhase phase, const KernelConfig& config, const std::string& sender);
msg::WorldDelta delta(const CycleReport& report, const std::string& sender);
msg::Score score(const CycleReport& report, const std::string& sender);
msg::AgentState agent_state(const AgentBody& body);

}  // namespace fais::kernel::wire
