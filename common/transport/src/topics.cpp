// The type half of the topic table (topics.hpp): the one file that includes PubSubTypes headers.
#include "fais/transport/topics.hpp"

#include "fais/msg/agentPubSubTypes.h"
#include "fais/msg/firePubSubTypes.h"
#include "fais/msg/gisPubSubTypes.h"
#include "fais/msg/kernelPubSubTypes.h"

namespace fais::transport {

using eprosima::fastdds::dds::TopicDataType;

TopicDataType* TopicTraits<msg::MapInfo>::make_type() { return new msg::MapInfoPubSubType(); }
TopicDataType* TopicTraits<msg::Building>::make_type() { return new msg::BuildingPubSubType(); }
TopicDataType* TopicTraits<msg::Road>::make_type() { return new msg::RoadPubSubType(); }
TopicDataType* TopicTraits<msg::WorldPart>::make_type() { return new msg::WorldPartPubSubType(); }
TopicDataType* TopicTraits<msg::Scenario>::make_type() { return new msg::ScenarioPubSubType(); }
TopicDataType* TopicTraits<msg::GisStatus>::make_type() { return new msg::GisStatusPubSubType(); }
TopicDataType* TopicTraits<msg::AgentConnect>::make_type() { return new msg::AgentConnectPubSubType(); }
TopicDataType* TopicTraits<msg::AgentConnectReply>::make_type() { return new msg::AgentConnectReplyPubSubType(); }
TopicDataType* TopicTraits<msg::SimConnect>::make_type() { return new msg::SimConnectPubSubType(); }
TopicDataType* TopicTraits<msg::SimConnectReply>::make_type() { return new msg::SimConnectReplyPubSubType(); }
TopicDataType* TopicTraits<msg::KernelCycle>::make_type() { return new msg::KernelCyclePubSubType(); }
TopicDataType* TopicTraits<msg::AgentSense>::make_type() { return new msg::AgentSensePubSubType(); }
TopicDataType* TopicTraits<msg::AgentCommand>::make_type() { return new msg::AgentCommandPubSubType(); }
TopicDataType* TopicTraits<msg::SimCommands>::make_type() { return new msg::SimCommandsPubSubType(); }
TopicDataType* TopicTraits<msg::SimUpdate>::make_type() { return new msg::SimUpdatePubSubType(); }
TopicDataType* TopicTraits<msg::WorldDelta>::make_type() { return new msg::WorldDeltaPubSubType(); }
TopicDataType* TopicTraits<msg::Score>::make_type() { return new msg::ScorePubSubType(); }

}  // namespace fais::transport
