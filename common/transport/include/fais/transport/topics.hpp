#pragma once
// The topic table: the ONLY place that binds a topic name to its wire type and QoS kind
// (STYLE 5.4). A type without a TopicTraits specialisation cannot be written or read.
//
// Topic names say who talks: gis/* from the GIS, kernel/* from the kernel, agent/* from agents,
// sim/* from simulators (RCRS AK/KA/KS/SK naming). Every sample starts with msg::Header.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fais/msg/agent.h"
#include "fais/msg/common.h"
#include "fais/msg/fire.h"
#include "fais/msg/gis.h"
#include "fais/msg/kernel.h"

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace fais::transport {

/// How a topic's writers and readers behave. The QoS itself is built in code (qos.cpp), not in
/// XML, so it exists once for every participant profile and its resource limits are checked to be
/// consistent (G6); launch/qos/*.xml only choose transports and discovery.
enum class QosKind : std::uint8_t {
  /// One current value (status, map info): RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1. A late
  /// joiner gets the latest value.
  kLatest,
  /// One instance per entity or request (@key), each written once or rarely: RELIABLE,
  /// TRANSIENT_LOCAL, KEEP_LAST 1 *per instance*, up to kMaxInstances instances. Nothing is lost
  /// in a burst because each sample is a different instance (history depth is per instance), and
  /// rewriting an entity replaces it instead of blocking on a full KEEP_ALL history.
  kEntityState,
  /// Per-cycle traffic that must all arrive (commands, sense, updates): RELIABLE, VOLATILE,
  /// KEEP_ALL with bounded resources; a write blocks up to kMaxBlocking when readers lag (G6, G7).
  kEvents,
};

/// Instances a kEntityState topic can hold: paris has 4643 areas; room for bigger maps.
inline constexpr std::int32_t kMaxInstances = 65536;
/// Per-instance backlog of a kEvents topic (an agent's commands, a simulator's updates).
inline constexpr std::int32_t kMaxEventsPerInstance = 64;
/// Instances (agents, simulators) of a kEvents topic.
inline constexpr std::int32_t kMaxEventInstances = 1024;

/// Creates the PubSubType of a topic; the participant takes ownership.
using MakeType = eprosima::fastdds::dds::TopicDataType* (*)();

/// The type-erased row of the table for one topic.
struct TopicSpec {
  std::string_view name;
  QosKind qos;
  MakeType make_type;
  bool budgeted = false;  ///< writes go through the participant's flow controller, if it has one
};

/// Specialised once per wire type below; the primary template is left undefined on purpose.
template <class T>
struct TopicTraits;

/// A wire type that has a topic.
template <class T>
concept HasTopic = requires {
  { TopicTraits<T>::kName } -> std::convertible_to<std::string_view>;
  { TopicTraits<T>::kQos } -> std::convertible_to<QosKind>;
  { TopicTraits<T>::make_type() } -> std::same_as<eprosima::fastdds::dds::TopicDataType*>;
};

/// The table row of T.
template <HasTopic T>
TopicSpec topic_spec() {
  return {TopicTraits<T>::kName, TopicTraits<T>::kQos, &TopicTraits<T>::make_type,
          requires { requires TopicTraits<T>::kBudgeted; }};
}

/// The DDS partition of one agent's per-agent topics (kernel/sense): "agent_<id>".
inline std::string agent_partition(std::int32_t agent) { return "agent_" + std::to_string(agent); }

// ---- the table -------------------------------------------------------------------------------
// make_type() bodies are in topics.cpp, so only that file includes the heavy PubSubTypes headers.

template <> struct TopicTraits<msg::MapInfo> {
  static constexpr std::string_view kName = "gis/map_info";
  static constexpr QosKind kQos = QosKind::kLatest;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::Building> {
  static constexpr std::string_view kName = "gis/building";
  static constexpr QosKind kQos = QosKind::kEntityState;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::Road> {
  static constexpr std::string_view kName = "gis/road";
  static constexpr QosKind kQos = QosKind::kEntityState;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
/// The map in parts (idl/gis.idl): what processes read; gis/building and gis/road are for tools.
template <> struct TopicTraits<msg::WorldPart> {
  static constexpr std::string_view kName = "gis/world_part";
  static constexpr QosKind kQos = QosKind::kEntityState;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::Scenario> {
  static constexpr std::string_view kName = "gis/scenario";
  static constexpr QosKind kQos = QosKind::kLatest;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::GisStatus> {
  static constexpr std::string_view kName = "gis/status";
  static constexpr QosKind kQos = QosKind::kLatest;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::AgentConnect> {
  static constexpr std::string_view kName = "agent/connect";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
/// Transient-local so a reply reaches the requester even if its reader matched late.
template <> struct TopicTraits<msg::AgentConnectReply> {
  static constexpr std::string_view kName = "kernel/connect_reply";
  static constexpr QosKind kQos = QosKind::kEntityState;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::SimConnect> {
  static constexpr std::string_view kName = "sim/connect";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::SimConnectReply> {
  static constexpr std::string_view kName = "kernel/sim_connect_reply";
  static constexpr QosKind kQos = QosKind::kEntityState;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::KernelCycle> {
  static constexpr std::string_view kName = "kernel/cycle";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
/// Partitioned by agent (agent_partition): the kernel writes each agent's sense with a writer
/// of its own in that agent's partition, so an agent process's reader, in its own partition,
/// matches only its writer and receives no other agent's sense. One topic, one type: a tool
/// that subscribes in every partition ("*", `fais spy echo kernel/sense`) sees them all.
template <> struct TopicTraits<msg::AgentSense> {
  static constexpr std::string_view kName = "kernel/sense";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
/// Budgeted: an agent's speech rides on its commands (ParticipantOptions::flow_bytes).
template <> struct TopicTraits<msg::AgentCommand> {
  static constexpr std::string_view kName = "agent/command";
  static constexpr QosKind kQos = QosKind::kEvents;
  static constexpr bool kBudgeted = true;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::SimCommands> {
  static constexpr std::string_view kName = "kernel/sim_commands";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::SimUpdate> {
  static constexpr std::string_view kName = "sim/update";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::WorldDelta> {
  static constexpr std::string_view kName = "kernel/world_delta";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};
template <> struct TopicTraits<msg::Score> {
  static constexpr std::string_view kName = "kernel/score";
  static constexpr QosKind kQos = QosKind::kEvents;
  static eprosima::fastdds::dds::TopicDataType* make_type();
};

}  // namespace fais::transport
