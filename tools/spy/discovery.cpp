// SpyParticipant: the spy's participant and its record of what discovery announced.
#include "discovery.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/transport/participant_qos.hpp"

namespace fais::spy {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

template <class T>
std::string text_of(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string durability_name(dds::DurabilityQosPolicyKind_t kind) {
  switch (kind) {
    case dds::VOLATILE_DURABILITY_QOS: return "volatile";
    case dds::TRANSIENT_LOCAL_DURABILITY_QOS: return "transient_local";
    case dds::TRANSIENT_DURABILITY_QOS: return "transient";
    case dds::PERSISTENT_DURABILITY_QOS: return "persistent";
  }
  return "unknown";
}

/// The fields writers and readers share (WriterProxyData and ReaderProxyData are unrelated types
/// with the same accessors).
template <class ProxyData>
EndpointInfo endpoint_of(const ProxyData& data, bool is_writer) {
  EndpointInfo e;
  e.is_writer = is_writer;
  e.guid = text_of(data.guid());
  e.participant = text_of(data.guid().guidPrefix);
  e.topic = data.topicName().to_string();
  e.type_name = data.typeName().to_string();
  e.keyed = data.topicKind() == rtps::WITH_KEY;
  e.reliable = data.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
  e.durability = durability_name(data.m_qos.m_durability.kind);
  e.exclusive_ownership = data.m_qos.m_ownership.kind == dds::EXCLUSIVE_OWNERSHIP_QOS;
  e.type_information = data.has_type_information() && data.type_information().assigned();
  e.type_object = data.has_type();
  return e;
}

}  // namespace

std::string Snapshot::participant_name(const std::string& guid_prefix) const {
  for (const auto& p : participants) {
    if (p.guid_prefix == guid_prefix) return p.name;
  }
  return "?";
}

SpyParticipant::SpyParticipant(const transport::ParticipantOptions& options, Wakeup& wakeup)
    : domain_(options.domain), wakeup_(wakeup) {
  dds::DomainParticipantQos qos = transport::participant_qos(options);
  if (!options.discovery_server.empty()) {
    // A CLIENT of a discovery server only hears of endpoints on topics it uses itself, and the
    // spy has none until echo creates its reader; a SUPER_CLIENT hears all the server knows.
    qos.wire_protocol().builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SUPER_CLIENT;
  }
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(domain_, qos, this, dds::StatusMask::none());
  if (participant_ == nullptr) throw TransportError("cannot create a DDS participant on domain " + std::to_string(domain_));
}

SpyParticipant::~SpyParticipant() {
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Snapshot SpyParticipant::snapshot() const {
  Snapshot out;
  std::lock_guard lock(mutex_);
  for (const auto& [prefix, p] : participants_) out.participants.push_back(p);
  for (const auto& [guid, e] : endpoints_) out.endpoints.push_back(e);
  std::stable_sort(out.endpoints.begin(), out.endpoints.end(), [](const EndpointInfo& a, const EndpointInfo& b) {
    if (a.is_writer != b.is_writer) return a.is_writer;
    return a.topic < b.topic;
  });
  return out;
}

std::vector<EndpointInfo> SpyParticipant::writers_of(const std::string& topic) const {
  std::vector<EndpointInfo> out;
  for (const auto& [guid, e] : endpoints_) {
    if (e.is_writer && e.topic == topic) out.push_back(e);
  }
  return out;
}

std::vector<EndpointInfo> SpyParticipant::wait_for_writers(const std::string& topic, Deadline deadline) {
  wakeup_.wait_until(deadline, [&] {
    std::lock_guard lock(mutex_);
    return !writers_of(topic).empty();
  });
  std::lock_guard lock(mutex_);
  return writers_of(topic);
}

void SpyParticipant::on_participant_discovery(dds::DomainParticipant* self, rtps::ParticipantDiscoveryInfo&& info) {
  using Status = rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  // Compared through the callback's argument: this may run before participant_ is assigned.
  if (info.info.m_guid.guidPrefix == self->guid().guidPrefix) return;
  const std::string prefix = text_of(info.info.m_guid.guidPrefix);
  {
    std::lock_guard lock(mutex_);
    if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
      participants_.erase(prefix);
      // A dropped participant's endpoints get no removal callbacks of their own.
      std::erase_if(endpoints_, [&](const auto& entry) { return entry.second.participant == prefix; });
    } else {
      ParticipantInfo p;
      p.guid_prefix = prefix;
      p.name = info.info.m_participantName.to_string();
      for (const auto& l : info.info.metatraffic_locators.unicast) p.locators.push_back(text_of(l));
      for (const auto& l : info.info.default_locators.unicast) p.locators.push_back(text_of(l));
      participants_[prefix] = std::move(p);
    }
  }
  wakeup_.notify();
}

void SpyParticipant::on_publisher_discovery(dds::DomainParticipant* self, rtps::WriterDiscoveryInfo&& info) {
  using Status = rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  if (info.info.guid().guidPrefix == self->guid().guidPrefix) return;
  {
    std::lock_guard lock(mutex_);
    if (info.status == Status::REMOVED_WRITER) {
      endpoints_.erase(text_of(info.info.guid()));
    } else {
      EndpointInfo e = endpoint_of(info.info, true);
      e.ownership_strength = static_cast<std::int32_t>(info.info.m_qos.m_ownershipStrength.value);
      endpoints_[e.guid] = std::move(e);
    }
  }
  wakeup_.notify();
}

void SpyParticipant::on_subscriber_discovery(dds::DomainParticipant* self, rtps::ReaderDiscoveryInfo&& info) {
  using Status = rtps::ReaderDiscoveryInfo::DISCOVERY_STATUS;
  if (info.info.guid().guidPrefix == self->guid().guidPrefix) return;
  {
    std::lock_guard lock(mutex_);
    if (info.status == Status::REMOVED_READER) {
      endpoints_.erase(text_of(info.info.guid()));
    } else {
      EndpointInfo e = endpoint_of(info.info, false);
      endpoints_[e.guid] = std::move(e);
    }
  }
  wakeup_.notify();
}

}  // namespace fais::spy
