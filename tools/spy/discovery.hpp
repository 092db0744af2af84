#pragma once
// The spy's DDS participant and what it has discovered of everyone else: participants, writers
// and readers with the QoS they announced. Tools only: includes Fast DDS headers (G17).

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "fais/transport/participant.hpp"

namespace fais::spy {

using Deadline = std::chrono::steady_clock::time_point;

/// One wait for everything the spy's main thread waits on: discovery, samples and a stop
/// request (SIGINT/SIGTERM). A producer changes its own state first and then calls notify(), which
/// takes this mutex, so a waiter that has just checked its predicate cannot miss the change.
class Wakeup {
public:
  void notify() {
    { std::lock_guard lock(mutex_); }
    cv_.notify_all();
  }
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopped_ = true;
    }
    cv_.notify_all();
  }
  bool stopped() const {
    std::lock_guard lock(mutex_);
    return stopped_;
  }
  /// Waits until `ready()`, a stop request or the deadline; returns ready(). `ready` may take
  /// other locks, never this one.
  template <class Pred>
  bool wait_until(Deadline deadline, Pred ready) {
    std::unique_lock lock(mutex_);
    cv_.wait_until(lock, deadline, [&] { return stopped_ || ready(); });
    return ready();
  }

private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stopped_ = false;
};

/// A participant someone else created, as SPDP announced it.
struct ParticipantInfo {
  std::string guid_prefix;
  std::string name;
  std::vector<std::string> locators;  ///< metatraffic and default unicast locators, as text
};

/// A writer or reader of someone else, as SEDP announced it. DDS discovery carries no HISTORY
/// policy (DDS 1.4 2.2.5: DCPSPublication and DCPSSubscription have none), so
/// history kind and depth cannot be known from outside a process.
struct EndpointInfo {
  bool is_writer = true;
  std::string guid;
  std::string participant;  ///< GUID prefix of its participant
  std::string topic;
  std::string type_name;
  bool keyed = false;
  bool reliable = false;
  /// "volatile", "transient_local", "transient" or "persistent".
  std::string durability;
  bool exclusive_ownership = false;
  std::int32_t ownership_strength = 0;  ///< writers with exclusive ownership
  /// XTypes TypeInformation (PID 0x75), which Cyclone DDS 0.10 rejects (G13); FAIS never sends it.
  bool type_information = false;
  bool type_object = false;  ///< the legacy TypeObject of Fast DDS
};

/// Everything discovered so far, copied out under the lock.
struct Snapshot {
  std::vector<ParticipantInfo> participants;  ///< by GUID prefix
  std::vector<EndpointInfo> endpoints;        ///< writers first, then readers, by topic
  /// The participant name of a GUID prefix, or "?" when its SPDP data has not arrived.
  std::string participant_name(const std::string& guid_prefix) const;
};

/// The spy's domain participant: made from the FAIS participant profile with the same checks as
/// every FAIS process (fais::transport::participant_qos), and a listener that records discovery.
/// It creates no writer, and its readers do not announce type information (the spy must not
/// break Cyclone tools on the same domain). Discovery callbacks run on Fast DDS threads and only
/// update the record; everything else happens on the caller's thread.
/// Throws fais::InputError for an unusable profile, fais::TransportError when DDS fails.
class SpyParticipant final : public eprosima::fastdds::dds::DomainParticipantListener {
public:
  /// `wakeup` is notified at every discovery change; it must outlive the participant.
  SpyParticipant(const transport::ParticipantOptions& options, Wakeup& wakeup);
  ~SpyParticipant() override;
  SpyParticipant(const SpyParticipant&) = delete;
  SpyParticipant& operator=(const SpyParticipant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }
  int domain() const { return domain_; }

  Snapshot snapshot() const;
  /// Waits until at least one writer of `topic` is known, the deadline passes or a stop is
  /// requested; returns the writers of `topic` known then (empty when none).
  std::vector<EndpointInfo> wait_for_writers(const std::string& topic, Deadline deadline);

  // See DomainParticipantListener.
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

private:
  std::vector<EndpointInfo> writers_of(const std::string& topic) const;  // mutex_ held

  int domain_;
  Wakeup& wakeup_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  mutable std::mutex mutex_;
  std::map<std::string, ParticipantInfo> participants_;  // by GUID prefix
  std::map<std::string, EndpointInfo> endpoints_;        // by GUID
};

}  // namespace fais::spy
