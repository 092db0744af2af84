#pragma once
// The one recipe for a FAIS participant's QoS: the XML profile, loaded explicitly, then what the
// process's options change in code (leave out shared memory, a discovery server, the lossy test
// transport). fais::transport::Participant uses it, and so do DDS tools that create their own
// participants (the spy), so every participant the project creates goes through the same checks.
// Includes Fast DDS headers: for participant.cpp and tools only (G17).

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdint>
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
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const ParticipantOptions& options,
                                                             std::shared_ptr<TransportFaults>* faults = nullptr);

}  // namespace fais::transport
