#pragma once
// `fais view --live`: joins a running FAIS system as a DDS tool (fais::transport, a participant
// named "fais_view": a tool's seat, loopback-only profile by default) and keeps a LiveState up to
// date from kernel/world_delta, kernel/score, kernel/cycle and kernel/connect_reply on a thread
// of its own. The HTTP thread only takes the lock to copy JSON out; it never waits on DDS.
//
// Not on DDS, so not in live mode: the brigades' targets (their reports are written at the end of
// a run: replay the run folder for them) and road closures (kernel config).

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "fais/msg/kernel.h"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/participant.hpp"
#include "fais/viewer/live_state.hpp"

namespace fais::viewer {

/// kernel/world_delta and kernel/score as LiveState takes them.
LiveDelta live_delta(const msg::WorldDelta& delta);
LiveScore live_score(const msg::Score& score);

struct LiveOptions {
  transport::ParticipantOptions participant;  ///< domain, qos_file; name is set to "fais_view"
  std::chrono::seconds start_timeout{30};     ///< for the gis's whole map
};

class LiveFeed {
public:
  /// Joins the domain and subscribes to kernel/* before anything else (a cycle written after
  /// that is not missed), then waits for the gis's whole map. Throws fais::InputError "no gis on
  /// domain N within T s (...)" when no gis showed up, "the gis on domain N sent no whole map
  /// within T s: ..." when one did but its map stayed incomplete, fais::Error "cancelled ..." when
  /// `keep_going` returned false.
  LiveFeed(const LiveOptions& options, const std::function<bool()>& keep_going);
  ~LiveFeed();
  LiveFeed(const LiveFeed&) = delete;
  LiveFeed& operator=(const LiveFeed&) = delete;

  const std::string& map_name() const { return map_name_; }
  std::size_t buildings() const { return buildings_; }
  /// LiveState::run_json / since, under the lock.
  nlohmann::json run_json() const;
  nlohmann::json since(int cycle) const;

private:
  void pump();

  transport::Participant participant_;
  transport::Wakeup wakeup_;  // before the readers that notify it
  transport::Reader<msg::WorldDelta> deltas_;
  transport::Reader<msg::Score> scores_;
  transport::Reader<msg::KernelCycle> cycles_;
  transport::Reader<msg::AgentConnectReply> replies_;
  std::string map_name_;
  std::size_t buildings_ = 0;
  mutable std::mutex mutex_;
  std::optional<LiveState> state_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fais::viewer
