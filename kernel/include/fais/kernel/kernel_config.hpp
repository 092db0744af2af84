#pragma once
// The kernel's own settings from kernel.cfg (rcrs-model.md 3.1, 3.2), with the run's overrides.

#include <optional>
#include <string>

#include "fais/core/config.hpp"

namespace fais::kernel {

enum class TimingMode { kLockstep, kRealtime };

struct KernelConfig {
  int timesteps = 300;          ///< kernel.timesteps: a run is cycles 1..timesteps
  int think_time_ms = 1000;     ///< kernel.agents.think-time: the command deadline of a cycle
  int ignore_until = 3;         ///< kernel.agents.ignoreuntil: every command before it is dropped
  int start_deadline_ms = 180000;  ///< kernel.startup.connect-time: start without the missing
  int simulator_deadline_ms = 10000;  ///< fais.kernel.simulator-time: wait for a simulator's update
  int initial_water_l = 15000;  ///< fire.tank.maximum: a brigade starts full
  TimingMode mode = TimingMode::kLockstep;

  /// Reads the keys above; a value of the wrong type throws InputError with file:line.
  static KernelConfig from(const Config& config);
};

TimingMode parse_mode(const std::string& text);  ///< "lockstep" | "realtime", else InputError
const char* to_string(TimingMode mode);

}  // namespace fais::kernel
