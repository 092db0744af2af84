// Participant: a DDS domain participant built from an explicitly loaded XML profile.
#include "participant_impl.hpp"

#include "fais/transport/participant_qos.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <unistd.h>

#include <cstdlib>
#include <set>
#include <sstream>

#include "fais/core/error.hpp"

namespace fais::transport {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace detail {

ParticipantImpl::ParticipantImpl(const ParticipantOptions& options) : domain_(options.domain), name_(options.name) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const dds::DomainParticipantQos qos = participant_qos(options, &faults_);
  flow_limit_ = options.flow_bytes > 0;
  if (options.seats && options.discovery_server.empty() && options.serve_discovery.empty() && seat_of(name_, *options.seats).hub) {
    // Agents announce to this hub's seat by port: moved on to another id, it would leave them
    // waiting for a reply that never comes. Say so now, naming the seat.
    const int id = qos.wire_protocol().participant_id;
    if (const auto port = taken_port(qos, domain_, id)) {
      throw TransportError("the " + name_ + " cannot take its discovery seat: participant id " + std::to_string(id) + " on DDS domain " +
                           std::to_string(domain_) + " (UDP port " + std::to_string(*port) +
                           ") was taken by another program after fais run chose the run's seats (--seats " + seats_text(*options.seats) +
                           "); agents would announce themselves to that program. Start the run again, or on another --domain");
    }
  }
  participant_ = factory->create_participant(domain_, qos, this, dds::StatusMask::none());
  if (participant_ == nullptr) {
    throw TransportError("cannot create a DDS participant on domain " + std::to_string(domain_));
  }
  // Only discovery callbacks: the endpoints have their own listeners.
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    factory->delete_participant(participant_);
    throw TransportError("cannot create a DDS publisher/subscriber on domain " + std::to_string(domain_));
  }
}

ParticipantImpl::~ParticipantImpl() {
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

namespace {

/// The entity of `cache` for `partition`, made with `make(qos)` from `default_qos` on first use.
template <class Entity, class Qos, class Make>
Entity* in_partition(std::map<std::string, Entity*>& cache, const std::string& partition, Qos qos, Make make, const char* what) {
  Entity*& entity = cache[partition];
  if (entity == nullptr) {
    qos.partition().push_back(partition.c_str());
    entity = make(qos);
    if (entity == nullptr) throw TransportError(std::string("cannot create a DDS ") + what + " in partition " + partition);
  }
  return entity;
}

}  // namespace

dds::Publisher* ParticipantImpl::publisher(const std::string& partition) {
  if (partition.empty()) return publisher_;
  std::lock_guard lock(mutex_);
  return in_partition(partition_publishers_, partition, dds::PUBLISHER_QOS_DEFAULT,
                      [&](const dds::PublisherQos& qos) { return participant_->create_publisher(qos); }, "publisher");
}

dds::Subscriber* ParticipantImpl::subscriber(const std::string& partition) {
  if (partition.empty()) return subscriber_;
  std::lock_guard lock(mutex_);
  return in_partition(partition_subscribers_, partition, dds::SUBSCRIBER_QOS_DEFAULT,
                      [&](const dds::SubscriberQos& qos) { return participant_->create_subscriber(qos); }, "subscriber");
}

dds::Topic* ParticipantImpl::acquire_topic(const TopicSpec& spec) {
  std::lock_guard lock(mutex_);
  auto it = topics_.find(spec.name);
  if (it == topics_.end()) {
    dds::TypeSupport type(spec.make_type());
    // Do not announce XTypes TypeInformation: Cyclone DDS 0.10 rejects writers that do, and
    // our readers match on type names (toolchain.md G13).
    type->auto_fill_type_information(false);
    type->auto_fill_type_object(false);
    const std::string type_name = type.get_type_name();
    if (participant_->find_type(type_name).empty() && type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw TransportError("cannot register type " + type_name);
    }
    dds::Topic* topic = participant_->create_topic(std::string(spec.name), type_name, dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw TransportError("cannot create topic " + std::string(spec.name));
    it = topics_.emplace(std::string(spec.name), TopicEntry{topic, 0}).first;
  }
  ++it->second.users;
  return it->second.topic;
}

void ParticipantImpl::release_topic(const TopicSpec& spec) {
  std::lock_guard lock(mutex_);
  auto it = topics_.find(spec.name);
  if (it == topics_.end() || --it->second.users > 0) return;
  participant_->delete_topic(it->second.topic);
  topics_.erase(it);
}

std::vector<DiscoveredWriter> ParticipantImpl::discovered_writers() const {
  std::lock_guard lock(mutex_);
  std::vector<DiscoveredWriter> out;
  for (const auto& [guid, writer] : discovered_) out.push_back(writer);
  return out;
}

void ParticipantImpl::on_publisher_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  std::ostringstream guid;
  guid << info.info.guid();
  std::lock_guard lock(mutex_);
  if (info.status == Status::REMOVED_WRITER) {
    discovered_.erase(guid.str());
    return;
  }
  DiscoveredWriter writer;
  writer.topic = info.info.topicName().to_string();
  writer.type_name = info.info.typeName().to_string();
  writer.announces_type_information = info.info.has_type_information() && info.info.type_information().assigned();
  discovered_[guid.str()] = std::move(writer);
}

std::string ParticipantImpl::guid_prefix() const {
  std::ostringstream out;
  out << participant_->guid().guidPrefix;
  return out.str();
}

void ParticipantImpl::set_participant_lost(std::function<void(const std::string&)> callback) {
  std::lock_guard lock(mutex_);
  participant_lost_ = std::move(callback);
}

void ParticipantImpl::on_participant_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  if (info.status != Status::REMOVED_PARTICIPANT && info.status != Status::DROPPED_PARTICIPANT) return;
  std::ostringstream prefix;
  prefix << info.info.m_guid.guidPrefix;
  std::function<void(const std::string&)> callback;
  {
    std::lock_guard lock(mutex_);
    callback = participant_lost_;
  }
  if (callback) callback(prefix.str());
}

}  // namespace detail

Participant::Participant(const ParticipantOptions& options) : impl_(std::make_unique<detail::ParticipantImpl>(options)) {}
Participant::~Participant() = default;
int Participant::domain() const { return impl_->domain(); }
const std::string& Participant::name() const { return impl_->name(); }
std::vector<DiscoveredWriter> Participant::discovered_writers() const { return impl_->discovered_writers(); }
std::string Participant::guid_prefix() const { return impl_->guid_prefix(); }
std::optional<TransportDrops> Participant::transport_drops() const {
  if (!impl_->faults()) return std::nullopt;
  return impl_->faults()->counts();
}
void Participant::on_participant_lost(std::function<void(const std::string&)> callback) {
  impl_->set_participant_lost(std::move(callback));
}

}  // namespace fais::transport
