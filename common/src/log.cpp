#include "fais/core/log.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "fais/core/error.hpp"

namespace fais {

std::shared_ptr<spdlog::logger> make_process_logger(const std::string& name, const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  // from_str maps anything it does not know to "off"; only "off" itself may mean off.
  if (parsed == spdlog::level::off && level != "off") {
    throw InputError("--log-level: '" + level + "' is not one of trace, debug, info, warn, error, off");
  }
  // Plain stderr (no colour codes): logs usually end up in a run folder's files.
  auto logger = std::make_shared<spdlog::logger>(name, std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(parsed);
  logger->flush_on(spdlog::level::info);
  return logger;
}

}  // namespace fais
