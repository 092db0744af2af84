#pragma once
// The one recipe for a FAIS participant's QoS: the XML profile, loaded explicitly, then what the
// process's options change in code (leave out shared memory, a discovery server, the lossy test
// transport). fais::transport::Participant uses it, and so do DDS tools that create their own
// participants (the spy), so every participant the project creates goes through the same checks.
// Includes Fast DDS headers: for participant.cpp and tools only (G17).

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdint>
#include <optional>
#include <memory>

#include "fais/transport/participant.hpp"

namespace fais::transport {

/// The name of the flow controller of ParticipantOptions::flow_bytes. Fast DDS keeps the
/// pointer (const char*, G11): a literal outlives every participant.
inline constexpr const char* kBudgetFlowController = "fais_message_budget";

/// Shared between the participant and its transport's filter, which runs on DDS threads.
class TransportFaults {
public:
  virtual ~TransportFaults() = default;
  virtual TransportDrops counts() const = 0;
};

/// The QoS of a participant made with `options`. Neutralises Fast DDS's hidden configuration
/// (SKIP_DEFAULT_XML_FILE, profile and discovery-server environment variables), loads the
/// profile file once per process, refuses a profile on the built-in transports, then applies
/// udp_only, discovery_server and drop_data_percent. `faults` receives the drop counters when
/// drop_data_percent > 0. Throws fais::InputError naming the file or the option at fault.
/// The unicast port of participant `participant_id` on `domain` by the profile's port numbers
/// (RTPS 2.3 9.6.1.1: PB + DG domain + d1 + PG id for discovery, d3 for user traffic).
std::uint32_t unicast_port(const eprosima::fastdds::dds::DomainParticipantQos& qos, int domain, int participant_id, bool discovery);

/// Whether nothing on this host binds UDP `port` now: a bind to it on every address succeeds only
/// then (whatever address the other socket took), and is closed at once. Fast DDS moves a
/// participant whose port is taken on to the next id (port mutation) without telling, so a hub
/// looks before it sits.
bool udp_port_free(std::uint32_t port);
/// The first of participant `participant_id`'s unicast ports (discovery, then user data) that
/// another socket on this host holds; nullopt: the seat is free.
std::optional<std::uint32_t> taken_port(const eprosima::fastdds::dds::DomainParticipantQos& qos, int domain, int participant_id);

eprosima::fastdds::dds::DomainParticipantQos participant_qos(const ParticipantOptions& options,
                                                             std::shared_ptr<TransportFaults>* faults = nullptr);

}  // namespace fais::transport
