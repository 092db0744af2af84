#pragma once
// The firesim process's adapter: joins the kernel as a simulator, and each cycle takes the
// accepted extinguish actions and the brigades' positions (kernel/sim_commands), steps the
// FireModel, keeps a checkpoint, and answers with the changed buildings, the brigades' water and its verdict on every
// extinguish action (sim/update). Deterministic from the seed.

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "fais/core/stop_signal.hpp"
#include "fais/transport/participant.hpp"

namespace spdlog {
class logger;
}

namespace fais::sim_fire {

struct SimFireNodeOptions {
  std::filesystem::path map_dir;            ///< for resq-fire.cfg and the rest of the config
  std::optional<std::uint64_t> seed;        ///< overrides random.seed
  std::filesystem::path cache_dir;          ///< view-factor cache; empty: none
  /// The run's start-up deadline (--start-by) for the map and joining; empty: 120 s from now.
  std::optional<std::chrono::steady_clock::time_point> start_by;
  /// Written after every cycle (atomically): the model's whole state and the update it sent, so
  /// a killed simulator restarted with `resume` continues exactly (issue 5). Empty: none.
  std::filesystem::path checkpoint_file;
  bool resume = false;                      ///< start from checkpoint_file instead of cycle 0
  /// Fault injection (fais run --kill firesim@N:after-update): once the update of this cycle is
  /// acknowledged, exit at once with code 70, before writing the cycle's checkpoint.
  std::optional<int> crash_after_update;
};

class SimFireNode {
public:
  SimFireNode(transport::Participant& participant, SimFireNodeOptions options, StopLatch& stop,
              std::shared_ptr<spdlog::logger> log);
  ~SimFireNode();
  /// Runs until the kernel shuts the run down or stop; returns an exit code.
  int run();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fais::sim_fire
