// fais_spy's flags, their checks, and what a parse leaves to be checked.
#include "cli.hpp"

#include <cstdlib>
#include <limits>
#include <string>

#include "fais/core/error.hpp"

namespace fais::spy {

namespace {

/// A number of seconds, > 0 (or >= 0 with `zero_ok`), with an error message a person can read
/// (CLI::PositiveNumber prints its range up to DBL_MAX in full).
CLI::Validator seconds(bool zero_ok) {
  return CLI::Validator(
      [zero_ok](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const double value = std::stod(text, &used);
          if (used == text.size() && (value > 0 || (zero_ok && value == 0))) return {};
        } catch (const std::exception&) {
        }
        return "'" + text + "' is not a " + (zero_ok ? "non-negative" : "positive") + " number of seconds";
      },
      zero_ok ? "SECONDS>=0" : "SECONDS>0");
}

}  // namespace

void add_command_line(CLI::App& app, CommandLine& line) {
  app.footer(
      "examples (the domain is the run's: fais run prints it, run.json has it):\n"
      "  fais_spy list --domain 7                        participants, writers and readers, as tables\n"
      "  fais_spy list --domain 7 --json                 the same as JSON lines\n"
      "  fais_spy echo kernel/score --domain 7           every score, one JSON object per line\n"
      "  fais_spy echo gis/map_info --count 1 --domain 7 the map info a late joiner gets");
  // Extras are collected and refused after the parse, so that a mistyped command is named in the
  // error rather than reported as "a subcommand is required".
  app.require_subcommand(0, 1);
  app.allow_extras();
  // The node flags may come before or after the command: `fais_spy list --domain 7`.
  app.fallthrough();
  auto& p = line.participant;
  app.add_option("--qos", p.qos_file, "Fast DDS XML profile file (default: loopback only)")->check(CLI::ExistingFile);
  app.add_option("--domain", line.domain, "DDS domain id of the run to look at (default: $FAIS_DOMAIN)")->check(CLI::Range(0, 232));
  app.add_flag("--udp-only", p.udp_only, "leave the profile's shared-memory transport out");
  app.add_option("--discovery-server", p.discovery_server,
                 "ADDRESS:PORT of a Fast DDS discovery server (fast-discovery-server -i 0) to discover peers through");

  line.list_cmd = app.add_subcommand("list", "discover for a while, then print every participant, writer and reader");
  line.list_cmd->add_option("--duration", line.list.duration_s, "seconds to listen (default 3)")->check(seconds(false));
  line.list_cmd->add_flag("--json", line.list.json, "one JSON object per line instead of tables");

  line.echo_cmd = app.add_subcommand("echo", "print the samples of a topic as JSON lines (one object per sample)");
  line.echo_cmd->add_option("topic", line.echo.topic, "topic name, e.g. kernel/score (fais_spy list shows them)")->required();
  line.count_opt = line.echo_cmd->add_option("--count", line.count, "exit after this many samples")
                       ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
  line.duration_opt = line.echo_cmd->add_option("--duration", line.duration_s, "exit after this many seconds")->check(seconds(false));
  line.echo_cmd->add_option("--wait", line.echo.wait_s, "seconds to wait for a writer of the topic before giving up (default 10)")
      ->check(seconds(true));
}

void complete_command_line(const CLI::App& app, CommandLine& line) {
  const bool has_command = *line.list_cmd || *line.echo_cmd;
  if (const auto extra = app.remaining(); !extra.empty()) {
    std::string words;
    for (const auto& w : extra) words += (words.empty() ? "" : " ") + w;
    throw InputError(std::string(has_command ? "unexpected argument(s): " : "unknown command: ") + words +
                     " (fais_spy list | fais_spy echo TOPIC; see --help)");
  }
  if (!has_command) throw InputError("give a command: fais_spy list, or fais_spy echo TOPIC (see --help)");
  // A spy on a domain of its own (domain_for_run's pid fallback) would see nothing and say
  // nothing useful: insist on the run's.
  const char* env = std::getenv("FAIS_DOMAIN");
  if (!line.domain && (env == nullptr || *env == '\0')) {
    throw InputError("which run? give --domain N or set FAIS_DOMAIN (fais run prints its domain; run.json has it)");
  }
  line.participant.domain = transport::domain_for_run(line.domain);
  line.participant.name = "fais_spy";
  if (line.count_opt->count() > 0) line.echo.count = line.count;
  if (line.duration_opt->count() > 0) line.echo.duration_s = line.duration_s;
}

}  // namespace fais::spy
