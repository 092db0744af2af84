#pragma once
// The flags every FAIS process takes (STYLE 5.3: --qos, --domain, --log-level), and the one
// mapping of errors to exit codes (STYLE 5.10). Header-only over CLI11, for mains only.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include "fais/core/error.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/participant.hpp"

namespace fais::transport {

struct NodeFlags {
  std::filesystem::path qos = default_qos_file();
  std::optional<int> domain;
  std::string log_level = "info";
  bool udp_only = false;
  std::string discovery_server;
  int drop_data_percent = 0;
  std::uint64_t drop_seed = 1;
  std::filesystem::path drop_report;
  std::string flow_limit;  ///< "BYTES/MS"
  std::string seats;       ///< the run's hub seats, "HUB=ID,..." (--seats); empty: default_seats()
  /// The run's one start-up deadline, Unix time in ms (--start-by): set by the launcher for every
  /// process it starts, so no process gives up on its own clock while the run still waits for
  /// it (a full team's late joiners). 0: none given.
  std::int64_t start_by_ms = 0;

  /// The start-up deadline on this process's steady clock: --start-by, else now + `fallback`.
  Deadline start_deadline(Clock::duration fallback) const {
    return start_by_ms > 0 ? deadline_at_unix_ms(start_by_ms) : deadline_in(fallback);
  }

  /// Participant options for a process called `name` ("gis", "kernel", ...).
  ParticipantOptions participant(const std::string& name) const {
    ParticipantOptions options;
    options.qos_file = qos;
    options.domain = domain_for_run(domain);
    options.name = name;
    options.udp_only = udp_only;
    options.discovery_server = discovery_server;
    options.drop_data_percent = drop_data_percent;
    options.drop_seed = drop_seed;
    if (!seats.empty()) options.seats = parse_seats(seats);
    if (!flow_limit.empty()) {
      const auto slash = flow_limit.find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("no /");
        std::size_t used = 0;
        options.flow_bytes = std::stoll(flow_limit.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("bytes");
        options.flow_period_ms = std::stoll(flow_limit.substr(slash + 1), &used);
        if (used != flow_limit.size() - slash - 1) throw std::invalid_argument("ms");
      } catch (const std::logic_error&) {
        throw InputError("--flow-limit: '" + flow_limit + "' is not BYTES/MS, e.g. 8704/50");
      }
    }
    return options;
  }

  /// At the end of a process: writes what its lossy transport dropped to --drop-report (JSON,
  /// read by `fais run` into run.json) and returns it as a log line; empty when not lossy.
  std::string report_drops(const Participant& participant) const {
    const auto drops = participant.transport_drops();
    if (!drops) return {};
    const std::string json = "{\"process\": \"" + participant.name() + "\", \"percent\": " + std::to_string(drop_data_percent) +
                             ", \"data_sent\": " + std::to_string(drops->data_sent) + ", \"dropped\": " + std::to_string(drops->dropped) + "}\n";
    if (!drop_report.empty()) {
      const auto tmp = drop_report.string() + ".tmp";
      std::ofstream(tmp) << json;
      std::filesystem::rename(tmp, drop_report);
    }
    return "transport dropped " + std::to_string(drops->dropped) + " of " + std::to_string(drops->data_sent) +
           " user DATA submessages sent (--drop-data " + std::to_string(drop_data_percent) + ")";
  }
};

inline void add_node_flags(CLI::App& app, NodeFlags& flags) {
  app.add_option("--qos", flags.qos, "Fast DDS XML profile file (default: loopback only)")->check(CLI::ExistingFile);
  app.add_option("--domain", flags.domain, "DDS domain id of the run (default: $FAIS_DOMAIN, else 1 + pid % 200)")
      ->check(CLI::Range(0, 232));
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error or off");
  app.add_flag("--udp-only", flags.udp_only, "leave the profile's shared-memory transport out");
  app.add_option("--discovery-server", flags.discovery_server,
                 "ADDRESS:PORT of a Fast DDS discovery server (fast-discovery-server -i 0) to discover peers through");
  app.add_option("--drop-data", flags.drop_data_percent,
                 "percent of this process's user DATA submessages to drop on send (seeded; each sample at most once; UDP only)")
      ->check(CLI::Range(0, 100));
  app.add_option("--drop-seed", flags.drop_seed, "seed of the --drop-data draws");
  app.add_option("--drop-report", flags.drop_report, "JSON file for the --drop-data counts at the end");
  app.add_option("--flow-limit", flags.flow_limit, "BYTES/MS: a flow controller on this process's agent/command writer");
  app.add_option("--seats", flags.seats,
                 "HUB=ID,...: the participant id of each of the run's fais_run, gis, kernel and firesim (set by fais run and "
                 "fais node; default: fais_run=3,firesim=2,gis=0,kernel=1)");
  app.add_option("--start-by", flags.start_by_ms,
                 "the run's start-up deadline, Unix time in ms (set by fais run and fais node; default: this process's own)");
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
