// fais_spy echo TOPIC: a reader of any FAIS topic through a DynamicType, printing JSON lines.
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicDataPtr.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>

#include <algorithm>
#include <deque>
#include <mutex>
#include <sstream>
#include <utility>

#include "dynamic_json.hpp"
#include "fais/core/error.hpp"
#include "spy.hpp"
#include "type_registry.hpp"

namespace fais::spy {

namespace dds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

namespace {

/// Instances and backlog the reader accepts. The listener drains the history at every arrival,
/// so these bound only a burst that arrives faster than it is taken: room for every entity of the
/// biggest map at once (gis/building is one instance per building), consistent (G6).
constexpr std::int32_t kMaxInstances = 65536;
constexpr std::int32_t kMaxSamplesPerInstance = 64;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

std::string describe_seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

/// A reader QoS that every writer found so far offers: RxO rules make a reader incompatible
/// with a writer that offers less (VOLATILE < TRANSIENT_LOCAL, BEST_EFFORT < RELIABLE) or a
/// different ownership kind. Transient-local where all writers are, so late-joiner topics
/// (gis/map_info, gis/building) deliver what was written before the spy came.
dds::DataReaderQos reader_qos(const std::vector<EndpointInfo>& writers) {
  const bool reliable = std::all_of(writers.begin(), writers.end(), [](const EndpointInfo& w) { return w.reliable; });
  const bool durable = std::all_of(writers.begin(), writers.end(), [](const EndpointInfo& w) { return w.durability != "volatile"; });
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = durable ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.ownership().kind = writers.front().exclusive_ownership ? dds::EXCLUSIVE_OWNERSHIP_QOS : dds::SHARED_OWNERSHIP_QOS;
  // KEEP_ALL: a spy that silently lost samples in a burst would mislead (G7).
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = kMaxSamplesPerInstance;
  qos.resource_limits().max_samples = kMaxInstances * kMaxSamplesPerInstance;
  qos.resource_limits().allocated_samples = 64;
  // Unbounded sequences make a DynamicPubSubType's size bound huge; preallocating it per sample
  // would cost memory for nothing.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  return qos;
}

/// The topic, its type support and a reader; the listener moves samples to a mailbox that the
/// main thread prints from. The mailbox is unbounded on purpose: a paused terminal then costs
/// the spy memory, instead of filling a reliable history and blocking the run's writers (G7).
class EchoReader final : public dds::DataReaderListener {
public:
  EchoReader(SpyParticipant& spy, Wakeup& wakeup, const std::string& topic_name, const types::DynamicType_ptr& type,
             const dds::DataReaderQos& qos)
      : participant_(spy.participant()), wakeup_(wakeup), type_(type), support_(new types::DynamicPubSubType(type)) {
    // No TypeInformation or TypeObject in our SEDP: Cyclone DDS 0.10 rejects endpoints that
    // announce it (G13), and FAIS's own endpoints match on type names only.
    support_->auto_fill_type_information(false);
    support_->auto_fill_type_object(false);
    const std::string type_name = support_.get_type_name();
    if (support_.register_type(participant_) != ReturnCode_t::RETCODE_OK) throw TransportError("cannot register type " + type_name);
    topic_ = participant_->create_topic(topic_name, type_name, dds::TOPIC_QOS_DEFAULT);
    if (topic_ == nullptr) throw TransportError("cannot create topic " + topic_name + " of type " + type_name);
    // Every partition: kernel/sense has one per agent (fais::transport::agent_partition), and a
    // tool must see every agent's. "*" does not match the default partition in Fast DDS 2.9
    // (a writer without partitions matches a reader's name "" only), so both.
    dds::SubscriberQos subscriber_qos = dds::SUBSCRIBER_QOS_DEFAULT;
    subscriber_qos.partition().push_back("");
    subscriber_qos.partition().push_back("*");
    subscriber_ = participant_->create_subscriber(subscriber_qos);
    if (subscriber_ == nullptr) throw TransportError("cannot create a subscriber");
    reader_ = subscriber_->create_datareader(topic_, qos, this, dds::StatusMask::data_available());
    if (reader_ == nullptr) throw TransportError("cannot create a reader on " + topic_name + " (see Fast DDS's log line above)");
  }
  ~EchoReader() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
    if (subscriber_ != nullptr) participant_->delete_subscriber(subscriber_);
    if (topic_ != nullptr) participant_->delete_topic(topic_);
  }
  EchoReader(const EchoReader&) = delete;
  EchoReader& operator=(const EchoReader&) = delete;

  bool has_samples() const {
    std::lock_guard lock(mutex_);
    return !mailbox_.empty();
  }
  std::deque<types::DynamicData_ptr> take_all() {
    std::lock_guard lock(mutex_);
    return std::exchange(mailbox_, {});
  }

  // See DataReaderListener.
  void on_data_available(dds::DataReader* reader) override {
    std::deque<types::DynamicData_ptr> arrived;
    for (;;) {
      types::DynamicData_ptr sample(types::DynamicDataFactory::get_instance()->create_data(type_));
      dds::SampleInfo info;
      if (reader->take_next_sample(sample.get(), &info) != ReturnCode_t::RETCODE_OK) break;
      // Disposals and unregistrations carry no data to print.
      if (info.valid_data) arrived.push_back(std::move(sample));
    }
    if (arrived.empty()) return;
    {
      std::lock_guard lock(mutex_);
      for (auto& s : arrived) mailbox_.push_back(std::move(s));
    }
    wakeup_.notify();
  }

private:
  dds::DomainParticipant* participant_;
  Wakeup& wakeup_;
  types::DynamicType_ptr type_;
  dds::TypeSupport support_;
  dds::Topic* topic_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::deque<types::DynamicData_ptr> mailbox_;
};

}  // namespace

int run_echo(SpyParticipant& spy, Wakeup& wakeup, const EchoOptions& options, std::ostream& out) {
  const auto start = Clock::now();
  // "Forever" as a date a condition variable can wait for (time_point::max overflows).
  const auto end = options.duration_s ? start + seconds(*options.duration_s) : start + std::chrono::hours(24 * 365);
  const double wait_s = options.duration_s ? std::min(options.wait_s, *options.duration_s) : options.wait_s;

  const std::vector<EndpointInfo> writers = spy.wait_for_writers(options.topic, start + seconds(wait_s));
  if (writers.empty()) {
    if (wakeup.stopped()) return kExitOk;
    throw InputError("no writer of topic '" + options.topic + "' discovered on domain " + std::to_string(spy.domain()) +
                     " within " + describe_seconds(wait_s) + " (fais_spy list shows the topics there are)");
  }
  const std::string& type_name = writers.front().type_name;
  for (const EndpointInfo& w : writers) {
    if (w.type_name != type_name) {
      throw InputError("topic '" + options.topic + "' has writers of two types, " + type_name + " and " + w.type_name);
    }
  }
  const types::DynamicType_ptr type = fais_dynamic_type(type_name);
  if (!type) {
    throw InputError("topic '" + options.topic + "' has type " + type_name + ", which is not a type of FAIS's idl/*.idl");
  }

  // Created here, on the main thread: a reader made inside a discovery callback crashes Fast DDS
  // 2.9 in TypeObjectFactory::fill_complete_information (toolchain.md 9c).
  EchoReader reader(spy, wakeup, options.topic, type, reader_qos(writers));
  std::uint64_t printed = 0;
  while (!wakeup.stopped() && (!options.count || printed < *options.count)) {
    if (!wakeup.wait_until(end, [&] { return reader.has_samples(); })) break;
    for (const auto& sample : reader.take_all()) {
      out << to_json(*sample, type).dump() << '\n';
      if (options.count && ++printed >= *options.count) break;
    }
    out.flush();
  }
  out.flush();
  return kExitOk;
}

}  // namespace fais::spy
