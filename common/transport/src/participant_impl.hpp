#pragma once
// Private to fais::transport: the Fast DDS side of Participant, shared by the endpoints.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "fais/transport/participant.hpp"
#include "fais/transport/participant_qos.hpp"
#include "fais/transport/topics.hpp"

namespace fais::transport::detail {

class ParticipantImpl : public eprosima::fastdds::dds::DomainParticipantListener {
public:
  ParticipantImpl(const ParticipantOptions& options);
  ~ParticipantImpl() override;

  /// The topic of `spec`, created (and its type registered) on first use; shared by every
  /// endpoint of this participant on that topic. Released with release_topic.
  eprosima::fastdds::dds::Topic* acquire_topic(const TopicSpec& spec);
  void release_topic(const TopicSpec& spec);

  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  /// The publisher or subscriber of one DDS partition, made on first use ("" is the default
  /// one above). Kept until the participant goes: a partition is one entity, not one per endpoint.
  eprosima::fastdds::dds::Publisher* publisher(const std::string& partition);
  eprosima::fastdds::dds::Subscriber* subscriber(const std::string& partition);
  int domain() const { return domain_; }
  const std::string& name() const { return name_; }
  std::vector<DiscoveredWriter> discovered_writers() const;

  std::string guid_prefix() const;
  const std::shared_ptr<TransportFaults>& faults() const { return faults_; }
  bool has_flow_limit() const { return flow_limit_; }
  void set_participant_lost(std::function<void(const std::string&)> callback);
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

private:
  struct TopicEntry {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    int users = 0;
  };

  int domain_;
  std::shared_ptr<TransportFaults> faults_;  ///< the lossy transport's counters, or null
  bool flow_limit_ = false;                  ///< kBudgetFlowController exists
  std::string name_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  mutable std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> partition_publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> partition_subscribers_;
  std::map<std::string, TopicEntry, std::less<>> topics_;
  std::map<std::string, DiscoveredWriter> discovered_;  // by writer GUID
  std::function<void(const std::string&)> participant_lost_;
};

}  // namespace fais::transport::detail
