#pragma once
// The kernel process's adapter: gets the world from the gis, binds agents and simulators to the
// DDS writers that asked for them, and runs the Kernel's cycles over the kernel/* topics.
//
// Timing (issue 3): lockstep ends a cycle as soon as every controlled agent has answered;
// realtime always waits the think time. In both, the think time is a deadline: an agent that has
// not answered by then is idle for the cycle, and commands that come later are dropped and
// counted. An agent whose process is gone (DDS participant lease) is not waited for.

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/stop_signal.hpp"
#include "fais/kernel/kernel_config.hpp"
#include "fais/transport/participant.hpp"

namespace spdlog {
class logger;
}

namespace fais::kernel {

struct KernelNodeOptions {
  std::filesystem::path map_dir;         ///< for the configs (kernel, perception, comms, ...)
  std::optional<int> cycles;             ///< overrides kernel.timesteps
  std::optional<std::uint64_t> seed;     ///< overrides random.seed
  TimingMode mode = TimingMode::kLockstep;
  std::optional<int> think_time_ms;      ///< overrides kernel.agents.think-time
  std::optional<int> start_timeout_ms;   ///< overrides kernel.startup.connect-time
  /// The run's start-up deadline (--start-by): for the map and for every agent to join; it
  /// overrides start_timeout_ms and kernel.startup.connect-time.
  std::optional<std::chrono::steady_clock::time_point> start_by;
  int simulators = 0;                    ///< simulators to wait for before the first cycle
  std::optional<int> expected_agents;    ///< agents to wait for (default: every scenario agent)
  std::filesystem::path record_file;     ///< run.sqlite; empty: no record
  std::filesystem::path summary_file;    ///< summary.json at the end; empty: none
  std::filesystem::path closures_file;   ///< road closures (see README); empty: none
  std::vector<std::filesystem::path> config_files;  ///< merged over the map's config, in order
  /// Lockstep: how long a cycle waits for a simulator that joined and then went quiet or away (a
  /// killed fire simulator being restarted from its checkpoint) before going on without it.
  int simulator_rejoin_ms = 60000;
};

class KernelNode {
public:
  KernelNode(transport::Participant& participant, KernelNodeOptions options, StopLatch& stop,
             std::shared_ptr<spdlog::logger> log);
  ~KernelNode();
  /// Runs the whole simulation; returns an exit code.
  int run();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fais::kernel
