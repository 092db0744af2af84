#pragma once
// fais_spy's command line: the node flags of every FAIS process that a spy needs (--qos,
// --domain, --udp-only, --discovery-server) and its two commands, list and echo.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>

#include "fais/transport/participant.hpp"
#include "spy.hpp"

namespace fais::spy {

/// What the command line asked for. CLI11 binds to its members, so it stays where it was made.
struct CommandLine {
  transport::ParticipantOptions participant;  ///< complete after complete_command_line()
  std::optional<int> domain;
  ListOptions list;
  EchoOptions echo;  ///< count and duration_s set by complete_command_line()

  CLI::App* list_cmd = nullptr;
  CLI::App* echo_cmd = nullptr;
  std::uint64_t count = 0;
  double duration_s = 0;
  CLI::Option* count_opt = nullptr;
  CLI::Option* duration_opt = nullptr;

  CommandLine() = default;
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;
  bool is_list() const { return list_cmd != nullptr && *list_cmd; }
};

/// Declares fais_spy's flags and commands on `app`, bound to `line`.
void add_command_line(CLI::App& app, CommandLine& line);

/// After a successful parse: refuses leftover arguments, a missing command and a missing domain
/// (--domain or $FAIS_DOMAIN), all as fais::InputError; fills in the participant options.
void complete_command_line(const CLI::App& app, CommandLine& line);

}  // namespace fais::spy
