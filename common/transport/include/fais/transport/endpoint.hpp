#pragma once
// Typed writers and readers over the topic table. The DDS work happens in type-erased bases
// (endpoint.cpp), so this header pulls in no Fast DDS header and each typed endpoint costs a few
// lines of template code.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fais/transport/participant.hpp"
#include "fais/transport/topics.hpp"

namespace fais::transport {

using Clock = std::chrono::steady_clock;
using Deadline = Clock::time_point;

/// A deadline `d` from now.
inline Deadline deadline_in(Clock::duration d) { return Clock::now() + d; }

/// Now as Unix time in ms: how a deadline travels between processes (--start-by), since each
/// process's steady clock has its own origin.
inline std::int64_t unix_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}
/// A Unix time in ms as a deadline on this process's steady clock.
inline Deadline deadline_at_unix_ms(std::int64_t unix_ms) { return Clock::now() + std::chrono::milliseconds(unix_ms - unix_ms_now()); }

/// Who wrote a sample: the writer's GUID and its participant's GUID prefix, as text. One FAIS
/// process has one participant, so `participant` names the process on the wire (what the kernel
/// binds an agent to, and what disappears when the process dies).
struct Origin {
  std::string writer;
  std::string participant;
  friend bool operator==(const Origin&, const Origin&) = default;
};

/// A sample with its origin.
template <class T>
struct Received {
  T sample;
  Origin origin;
};

/// One condition for a thread that waits on several readers (pass notify() as their on_arrival)
/// and on other events: notify() from any thread; wait_until returns at a notify or the deadline.
/// Declare it before the readers that call it, so they are destroyed first.
class Wakeup {
public:
  void notify() {
    {
      std::lock_guard lock(mutex_);
      pending_ = true;
    }
    cv_.notify_all();
  }
  /// Waits for a notify since the last wait, or the deadline.
  void wait_until(Deadline deadline) {
    std::unique_lock lock(mutex_);
    cv_.wait_until(lock, deadline, [&] { return pending_; });
    pending_ = false;
  }

private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
};

namespace detail {

/// A sample owned through a type-erased pointer.
using SamplePtr = std::unique_ptr<void, void (*)(void*)>;

class WriterBase {
public:
  WriterBase(Participant& participant, const TopicSpec& spec, const std::string& partition);
  ~WriterBase();
  WriterBase(const WriterBase&) = delete;
  WriterBase& operator=(const WriterBase&) = delete;
  bool write(const void* sample);
  std::size_t matched_readers() const;
  bool wait_for_readers(std::size_t count, Deadline deadline);
  bool wait_for_reader_of(const std::string& participant, Deadline deadline);
  bool wait_for_acknowledgments(Deadline deadline);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ReaderBase {
public:
  using MakeSample = SamplePtr (*)();
  ReaderBase(Participant& participant, const TopicSpec& spec, MakeSample make_sample, std::function<void()> on_arrival,
             const std::string& partition);
  ~ReaderBase();
  ReaderBase(const ReaderBase&) = delete;
  ReaderBase& operator=(const ReaderBase&) = delete;
  std::vector<std::pair<SamplePtr, Origin>> take_all();
  bool wait_for_data(Deadline deadline);
  std::size_t matched_writers() const;
  bool wait_for_writers(std::size_t count, Deadline deadline);
  void interrupt();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace detail

/// A DDS partition: endpoints in different partitions of one topic do not match. Empty: the
/// default partition. FAIS uses one per agent on kernel/sense (agent_partition), so each agent
/// process receives its own sense only, on the wire.
struct Partition {
  std::string name;
};

/// Writes samples of T on TopicTraits<T>::kName with TopicTraits<T>::kQos. Thread-safe.
template <HasTopic T>
class Writer {
public:
  explicit Writer(Participant& participant, const Partition& partition = {})
      : base_(participant, topic_spec<T>(), partition.name) {}

  /// Publishes one sample; false if DDS refused it or a KEEP_ALL history stayed full for the
  /// reliability's max_blocking_time.
  bool write(const T& sample) { return base_.write(&sample); }
  /// Readers matched right now.
  std::size_t matched_readers() const { return base_.matched_readers(); }
  /// Blocks until at least `count` readers matched, or the deadline; true if they did.
  bool wait_for_readers(std::size_t count, Deadline deadline) { return base_.wait_for_readers(count, deadline); }
  /// Blocks until a reader of the participant `participant` (an Origin::participant, the GUID
  /// prefix) matched, or the deadline; true if one did. A VOLATILE sample written before the
  /// match never reaches that reader: answer a newcomer only once it can hear the answer.
  bool wait_for_reader_of(const std::string& participant, Deadline deadline) { return base_.wait_for_reader_of(participant, deadline); }
  /// Blocks until every matched reliable reader acknowledged every sample, or the deadline.
  bool wait_for_acknowledgments(Deadline deadline) { return base_.wait_for_acknowledgments(deadline); }

private:
  detail::WriterBase base_;
};

/// Receives samples of T. The DDS listener only moves arriving samples into a mailbox; the
/// owner's thread takes them with take(), after wait() if it has nothing else to do. Thread-safe.
template <HasTopic T>
class Reader {
public:
  /// `on_arrival`, if given, runs on a DDS thread after samples entered the mailbox: it lets one
  /// thread wait for several readers on one condition variable. It must not block or throw.
  explicit Reader(Participant& participant, std::function<void()> on_arrival = {}, const Partition& partition = {})
      : base_(participant, topic_spec<T>(), &make_sample, std::move(on_arrival), partition.name) {}

  /// Every sample received since the last take, oldest first (disposals are dropped).
  std::vector<T> take() {
    std::vector<T> out;
    auto samples = base_.take_all();
    out.reserve(samples.size());
    for (auto& s : samples) out.push_back(std::move(*static_cast<T*>(s.first.get())));
    return out;
  }
  /// As take(), with who wrote each sample.
  std::vector<Received<T>> take_with_origin() {
    std::vector<Received<T>> out;
    auto samples = base_.take_all();
    out.reserve(samples.size());
    for (auto& s : samples) out.push_back(Received<T>{std::move(*static_cast<T*>(s.first.get())), std::move(s.second)});
    return out;
  }
  /// Blocks until a sample is waiting, interrupt() is called, or the deadline; true if a sample waits.
  bool wait(Deadline deadline) { return base_.wait_for_data(deadline); }
  /// Writers matched right now.
  std::size_t matched_writers() const { return base_.matched_writers(); }
  /// Blocks until at least `count` writers matched, or the deadline; true if they did.
  bool wait_for_writers(std::size_t count, Deadline deadline) { return base_.wait_for_writers(count, deadline); }
  /// Wakes every wait() (for a node's stop()); later waits return at once.
  void interrupt() { base_.interrupt(); }

private:
  static detail::SamplePtr make_sample() {
    return detail::SamplePtr(new T(), [](void* p) { delete static_cast<T*>(p); });
  }
  detail::ReaderBase base_;
};

}  // namespace fais::transport
