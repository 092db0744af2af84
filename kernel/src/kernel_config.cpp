#include "fais/kernel/kernel_config.hpp"

#include "fais/core/error.hpp"

namespace fais::kernel {

namespace {
int positive(const Config& config, const std::string& key, int fallback, int minimum) {
  const auto value = config.get_int(key, fallback);
  if (value < minimum) {
    const auto at = config.origin(key);
    const std::string where = at ? at->file + ":" + std::to_string(at->line) + ": " : std::string();
    throw InputError(where + key + ": " + std::to_string(value) + " is below " + std::to_string(minimum));
  }
  return static_cast<int>(value);
}
}  // namespace

KernelConfig KernelConfig::from(const Config& config) {
  KernelConfig c;
  c.timesteps = positive(config, "kernel.timesteps", c.timesteps, 1);
  c.think_time_ms = positive(config, "kernel.agents.think-time", c.think_time_ms, 1);
  c.ignore_until = positive(config, "kernel.agents.ignoreuntil", c.ignore_until, 0);
  c.start_deadline_ms = positive(config, "kernel.startup.connect-time", c.start_deadline_ms, 0);
  c.simulator_deadline_ms = positive(config, "fais.kernel.simulator-time", c.simulator_deadline_ms, 1);
  c.initial_water_l = positive(config, "fire.tank.maximum", c.initial_water_l, 0);
  return c;
}

TimingMode parse_mode(const std::string& text) {
  if (text == "lockstep") return TimingMode::kLockstep;
  if (text == "realtime") return TimingMode::kRealtime;
  throw InputError("--mode: '" + text + "' is neither lockstep nor realtime");
}

const char* to_string(TimingMode mode) { return mode == TimingMode::kLockstep ? "lockstep" : "realtime"; }

}  // namespace fais::kernel
