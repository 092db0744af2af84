#pragma once
// The flags every FAIS process takes (STYLE 5.3: --qos, --domain, --log-level), and the one
// mapping of errors to exit codes (STYLE 5.10). Header-only over CLI11, for mains only.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <string>

#include "fais/core/error.hpp"
#include "fais/transport/participant.hpp"

namespace fais::transport {

struct NodeFlags {
  std::filesystem::path qos = default_qos_file();
  std::optional<int> domain;
  std::string log_level = "info";

  /// Participant options for a process called `name` ("gis", "kernel", ...).
  ParticipantOptions participant(const std::string& name) const {
    ParticipantOptions options;
    options.qos_file = qos;
    options.domain = domain_for_run(domain);
    options.name = name;
    return options;
  }
};

inline void add_node_flags(CLI::App& app, NodeFlags& flags) {
  app.add_option("--qos", flags.qos, "Fast DDS XML profile file (default: loopback only)")->check(CLI::ExistingFile);
  app.add_option("--domain", flags.domain, "DDS domain id of the run (default: $FAIS_DOMAIN, else 1 + pid % 200)")
      ->check(CLI::Range(0, 232));
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error or off");
}

/// Parses argv and runs `body`, mapping what escapes to an exit code, once for every process:
/// --help 0; a bad flag or fais::InputError 2 with one line on stderr; any other error 1.
inline int guarded_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << " (see --help)\n";
    return kExitBadInput;
  }
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace fais::transport
