// Participant: a DDS domain participant built from an explicitly loaded XML profile.
#include "participant_impl.hpp"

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

#ifndef FAIS_QOS_DIR
#error "FAIS_QOS_DIR must name launch/qos of the source tree"
#endif

namespace fais::transport {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::filesystem::path default_qos_file() { return std::filesystem::path(FAIS_QOS_DIR) / "localhost.xml"; }

int domain_for_run(std::optional<int> requested) {
  // Fast DDS computes ports as 7400 + 250 * domain + offsets; past 232 they leave the u16 range.
  constexpr int kMaxDomain = 232;
  int domain = 0;
  std::string origin;
  if (requested) {
    domain = *requested;
    origin = "--domain";
  } else if (const char* env = std::getenv("FAIS_DOMAIN"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    const long value = std::strtol(env, &end, 10);
    if (*end != '\0') throw InputError("FAIS_DOMAIN: '" + std::string(env) + "' is not a number");
    domain = static_cast<int>(value);
    origin = "FAIS_DOMAIN";
  } else {
    // A run of its own: tests started in parallel each get their own domain.
    return 1 + static_cast<int>(::getpid() % 200);
  }
  if (domain < 0 || domain > kMaxDomain) {
    throw InputError(origin + ": domain " + std::to_string(domain) + " is outside 0.." + std::to_string(kMaxDomain));
  }
  return domain;
}

namespace {

/// Fast DDS reads configuration from the working directory and the environment the first time
/// its factory runs. A FAIS process must get exactly the profile it was given, so turn both off.
void neutralise_hidden_configuration() {
  ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  ::unsetenv("FASTDDS_DEFAULT_PROFILES_FILE");
  ::unsetenv("FASTDDS_ENVIRONMENT_FILE");
  ::unsetenv("ROS_DISCOVERY_SERVER");
}

/// Loads each profile file once per process (Fast DDS keeps profiles globally).
void load_profile_file(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  const std::string path = std::filesystem::absolute(file).lexically_normal().string();
  if (loaded.contains(path)) return;
  if (!std::filesystem::is_regular_file(file)) throw InputError(path + ": QoS profile file not found");
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw InputError(path + ": not a valid Fast DDS profile file (see Fast DDS's log line above)");
  }
  loaded.insert(path);
}

}  // namespace

namespace detail {

ParticipantImpl::ParticipantImpl(const ParticipantOptions& options) : domain_(options.domain), name_(options.name) {
  neutralise_hidden_configuration();
  load_profile_file(options.qos_file);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw InputError(options.qos_file.string() + ": no participant profile '" + options.profile + "'");
  }
  // The built-in transports send multicast discovery out of every interface; a FAIS profile
  // must name its transports (launch/qos/localhost.xml, or an opt-in LAN profile).
  if (qos.transport().use_builtin_transports) {
    throw InputError(options.qos_file.string() + ": profile '" + options.profile +
                     "' uses Fast DDS's built-in transports; set <useBuiltinTransports>false</useBuiltinTransports> "
                     "and name the transports");
  }
  qos.name(name_.empty() ? std::string("fais") : name_);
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
void Participant::on_participant_lost(std::function<void(const std::string&)> callback) {
  impl_->set_participant_lost(std::move(callback));
}

}  // namespace fais::transport
