// Writer and reader bases: QoS by kind (topics.hpp QosKind), match and data waits.
#include "fais/transport/endpoint.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/common/InstanceHandle.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <set>
#include <sstream>

#include "fais/core/error.hpp"
#include "participant_impl.hpp"

namespace fais::transport::detail {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// A write to a full KEEP_ALL history blocks at most this long before it fails (G7).
const Duration_t kMaxBlocking{5, 0};
/// Reliable repair: heartbeats every 20 ms instead of Fast DDS's 3 s (G8), so a lost sample is
/// resent well within a cycle. A writer sends them only while a reader has not acknowledged
/// something. In lockstep a cycle waits for a dropped command's repair: with 10% of the agents'
/// DATA dropped, sakae with 10 brigades ran 16.2 cycles/s at 100 ms and 40.1 at 20 ms
/// (`fais bench faults`).
const Duration_t kHeartbeatPeriod{0, 20'000'000};
/// Heartbeats of the written-once topics (kLatest, kEntityState), which late joiners replay.
const Duration_t kReplayHeartbeatPeriod{0, 100'000'000};
/// How soon a writer answers a NACK and a reader a heartbeat.
const Duration_t kResponseDelay{0, 5'000'000};

dds::ResourceLimitsQosPolicy resource_limits(QosKind kind) {
  dds::ResourceLimitsQosPolicy limits;
  switch (kind) {
    case QosKind::kLatest:
      limits.max_instances = 1;
      limits.max_samples_per_instance = 1;
      limits.max_samples = 1;
      break;
    case QosKind::kEntityState:
      limits.max_instances = kMaxInstances;
      limits.max_samples_per_instance = 1;
      limits.max_samples = kMaxInstances;
      break;
    case QosKind::kEvents:
      limits.max_instances = kMaxEventInstances;
      limits.max_samples_per_instance = kMaxEventsPerInstance;
      limits.max_samples = kMaxEventInstances * kMaxEventsPerInstance;
      break;
  }
  // Grow on demand rather than preallocating tens of thousands of samples.
  limits.allocated_samples = 64;
  // max_samples >= max_instances * max_samples_per_instance, or creation fails (G6).
  return limits;
}

dds::HistoryQosPolicy history(QosKind kind) {
  dds::HistoryQosPolicy h;
  if (kind == QosKind::kEvents) {
    h.kind = dds::KEEP_ALL_HISTORY_QOS;
  } else {
    h.kind = dds::KEEP_LAST_HISTORY_QOS;
    h.depth = 1;
  }
  return h;
}

dds::DurabilityQosPolicyKind durability(QosKind kind) {
  return kind == QosKind::kEvents ? dds::VOLATILE_DURABILITY_QOS : dds::TRANSIENT_LOCAL_DURABILITY_QOS;
}

dds::DataWriterQos writer_qos(QosKind kind) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = kMaxBlocking;
  qos.durability().kind = durability(kind);
  qos.history() = history(kind);
  qos.resource_limits() = resource_limits(kind);
  if (kind == QosKind::kEvents) {
    qos.reliable_writer_qos().times.heartbeatPeriod = kHeartbeatPeriod;
  } else {
    // The world and the replies are written once and read by every late joiner: a heartbeat per
    // sample (piggyback) makes each of 60 readers acknowledge each of its samples, and a 20 ms
    // period repeats that for every reader still catching up. Nothing here is per cycle, so
    // repair can wait 100 ms (toolchain.md 15a: 60 late joiners of 2 400 samples, 83 s with the
    // defaults, 20-37 s with these two).
    qos.reliable_writer_qos().times.heartbeatPeriod = kReplayHeartbeatPeriod;
    qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
  }
  // Answer a NACK at once (Fast DDS's default, set here because repair time is part of the
  // contract: a sample lost on the wire is resent within about one heartbeat, 20 ms).
  qos.reliable_writer_qos().times.nackResponseDelay = kResponseDelay;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  return qos;
}

dds::DataReaderQos reader_qos(QosKind kind) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability(kind);
  qos.history() = history(kind);
  qos.resource_limits() = resource_limits(kind);
  qos.reliable_reader_qos().times.heartbeatResponseDelay = kResponseDelay;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  return qos;
}

/// The readers (or writers) matched right now, by participant, that waiters can block on.
class MatchCount {
public:
  void update(int change, std::string participant, std::size_t total) {
    {
      std::lock_guard lock(mutex_);
      count_ = total;
      if (change > 0) {
        participants_.insert(std::move(participant));
      } else if (change < 0) {
        if (auto it = participants_.find(participant); it != participants_.end()) participants_.erase(it);
      }
    }
    cv_.notify_all();
  }
  std::size_t get() const {
    std::lock_guard lock(mutex_);
    return count_;
  }
  bool wait_for(std::size_t n, Deadline deadline) {
    std::unique_lock lock(mutex_);
    return cv_.wait_until(lock, deadline, [&] { return count_ >= n; });
  }
  bool wait_for_participant(const std::string& participant, Deadline deadline) {
    std::unique_lock lock(mutex_);
    return cv_.wait_until(lock, deadline, [&] { return participants_.contains(participant); });
  }

private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::size_t count_ = 0;
  std::multiset<std::string> participants_;
};

Duration_t to_duration(Deadline deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
  if (left.count() <= 0) return Duration_t{0, 0};
  return Duration_t{static_cast<int32_t>(left.count() / 1'000'000'000), static_cast<uint32_t>(left.count() % 1'000'000'000)};
}

Origin origin_of(const eprosima::fastrtps::rtps::GUID_t& writer) {
  std::ostringstream w;
  w << writer;
  std::ostringstream p;
  p << writer.guidPrefix;
  return Origin{w.str(), p.str()};
}

}  // namespace

// ---- writer -----------------------------------------------------------------------------------

struct WriterBase::Impl : dds::DataWriterListener {
  ParticipantImpl& participant;
  TopicSpec spec;
  dds::Publisher* publisher = nullptr;
  dds::DataWriter* writer = nullptr;
  MatchCount matched;

  Impl(ParticipantImpl& p, const TopicSpec& s, const std::string& partition)
      : participant(p), spec(s), publisher(p.publisher(partition)) {
    dds::Topic* topic = participant.acquire_topic(spec);
    dds::DataWriterQos qos = writer_qos(spec.qos);
    if (spec.budgeted && participant.has_flow_limit()) {
      // A flow controller needs an asynchronous writer; KEEP_ALL (kEvents) keeps what waits for
      // the next period instead of overwriting it (toolchain.md section 5).
      qos.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
      qos.publish_mode().flow_controller_name = kBudgetFlowController;
    }
    writer = publisher->create_datawriter(topic, qos, this,
                                                        dds::StatusMask::publication_matched());
    if (writer == nullptr) {
      participant.release_topic(spec);
      throw TransportError("cannot create a writer on " + std::string(spec.name));
    }
  }
  ~Impl() override {
    writer->set_listener(nullptr);
    publisher->delete_datawriter(writer);
    participant.release_topic(spec);
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) override {
    const auto reader = eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
    matched.update(status.current_count_change, origin_of(reader).participant, static_cast<std::size_t>(status.current_count));
  }
};

WriterBase::WriterBase(Participant& participant, const TopicSpec& spec, const std::string& partition)
    : impl_(std::make_unique<Impl>(participant.impl(), spec, partition)) {}
WriterBase::~WriterBase() = default;

bool WriterBase::write(const void* sample) { return impl_->writer->write(const_cast<void*>(sample)); }
std::size_t WriterBase::matched_readers() const { return impl_->matched.get(); }
bool WriterBase::wait_for_readers(std::size_t count, Deadline deadline) { return impl_->matched.wait_for(count, deadline); }
bool WriterBase::wait_for_reader_of(const std::string& participant, Deadline deadline) {
  return impl_->matched.wait_for_participant(participant, deadline);
}
bool WriterBase::wait_for_acknowledgments(Deadline deadline) {
  return impl_->writer->wait_for_acknowledgments(to_duration(deadline)) == ReturnCode_t::RETCODE_OK;
}

// ---- reader -----------------------------------------------------------------------------------

struct ReaderBase::Impl : dds::DataReaderListener {
  ParticipantImpl& participant;
  TopicSpec spec;
  MakeSample make_sample;
  std::function<void()> on_arrival;
  dds::Subscriber* subscriber = nullptr;
  dds::DataReader* reader = nullptr;
  MatchCount matched;

  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::pair<SamplePtr, Origin>> mailbox;
  bool interrupted = false;

  Impl(ParticipantImpl& p, const TopicSpec& s, MakeSample make, std::function<void()> arrival, const std::string& partition)
      : participant(p), spec(s), make_sample(make), on_arrival(std::move(arrival)), subscriber(p.subscriber(partition)) {
    dds::Topic* topic = participant.acquire_topic(spec);
    reader = subscriber->create_datareader(
        topic, reader_qos(spec.qos), this, dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
    if (reader == nullptr) {
      participant.release_topic(spec);
      throw TransportError("cannot create a reader on " + std::string(spec.name));
    }
  }
  ~Impl() override {
    reader->set_listener(nullptr);
    subscriber->delete_datareader(reader);
    participant.release_topic(spec);
  }

  // Runs on a Fast DDS thread: only move samples into the mailbox, so the reader's own history
  // never fills up (a full KEEP_ALL reader history would stall the writer).
  void on_data_available(dds::DataReader* r) override {
    std::deque<std::pair<SamplePtr, Origin>> arrived;
    for (;;) {
      SamplePtr sample = make_sample();
      dds::SampleInfo info;
      if (r->take_next_sample(sample.get(), &info) != ReturnCode_t::RETCODE_OK) break;
      if (info.valid_data) arrived.emplace_back(std::move(sample), origin_of(info.sample_identity.writer_guid()));
    }
    if (arrived.empty()) return;
    {
      std::lock_guard lock(mutex);
      for (auto& s : arrived) mailbox.push_back(std::move(s));
    }
    cv.notify_all();
    if (on_arrival) on_arrival();
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& status) override {
    const auto writer = eprosima::fastrtps::rtps::iHandle2GUID(status.last_publication_handle);
    matched.update(status.current_count_change, origin_of(writer).participant, static_cast<std::size_t>(status.current_count));
  }
};

ReaderBase::ReaderBase(Participant& participant, const TopicSpec& spec, MakeSample make_sample,
                       std::function<void()> on_arrival, const std::string& partition)
    : impl_(std::make_unique<Impl>(participant.impl(), spec, make_sample, std::move(on_arrival), partition)) {}
ReaderBase::~ReaderBase() = default;

std::vector<std::pair<SamplePtr, Origin>> ReaderBase::take_all() {
  std::lock_guard lock(impl_->mutex);
  std::vector<std::pair<SamplePtr, Origin>> out;
  out.reserve(impl_->mailbox.size());
  for (auto& s : impl_->mailbox) out.push_back(std::move(s));
  impl_->mailbox.clear();
  return out;
}

bool ReaderBase::wait_for_data(Deadline deadline) {
  std::unique_lock lock(impl_->mutex);
  impl_->cv.wait_until(lock, deadline, [&] { return !impl_->mailbox.empty() || impl_->interrupted; });
  return !impl_->mailbox.empty();
}

std::size_t ReaderBase::matched_writers() const { return impl_->matched.get(); }
bool ReaderBase::wait_for_writers(std::size_t count, Deadline deadline) { return impl_->matched.wait_for(count, deadline); }

void ReaderBase::interrupt() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->interrupted = true;
  }
  impl_->cv.notify_all();
}

}  // namespace fais::transport::detail
