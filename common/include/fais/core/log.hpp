#pragma once
// One spdlog logger per process, named after it ("gis", "kernel", "brigade.3"; STYLE 5.10).
// Declared here without spdlog's headers, which are slow to compile (toolchain.md G17).

#include <memory>
#include <string>

namespace spdlog {
class logger;
}

namespace fais {

/// A logger writing to stderr as "[time] [name] [level] message". `level` is one of trace,
/// debug, info, warn, error, off; anything else throws fais::InputError naming the flag.
std::shared_ptr<spdlog::logger> make_process_logger(const std::string& name, const std::string& level = "info");

}  // namespace fais
