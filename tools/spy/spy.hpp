#pragma once
// fais_spy's two commands over one SpyParticipant: `list` (who is on the domain, with which
// topics, types and QoS) and `echo TOPIC` (its samples as JSON lines). Both run on the caller's
// thread and return the process's exit code; bad input throws fais::InputError (exit 2).

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "discovery.hpp"

namespace fais::spy {

struct ListOptions {
  double duration_s = 3.0;  ///< how long to listen before printing
  bool json = false;        ///< one JSON object per line instead of tables
};

struct EchoOptions {
  std::string topic;
  std::optional<std::uint64_t> count;  ///< stop after this many samples
  std::optional<double> duration_s;    ///< stop after this long, from the start
  /// How long to wait for a writer of the topic before calling it unknown (capped by duration).
  double wait_s = 10.0;
};

/// Listens for `duration_s` (or until a stop request), then prints every participant, writer and
/// reader of others. Returns 0.
int run_list(SpyParticipant& spy, Wakeup& wakeup, const ListOptions& options, std::ostream& out);

/// Waits for a writer of the topic, builds the writer's announced type from FAIS's own TypeObjects
/// (TypeLookup over the wire mis-decodes nested structs in 2.9, toolchain.md 9c), reads with
/// the writers' durability and reliability, and prints each sample as one JSON line. Returns 0
/// after `count` samples, at `duration_s` or on a stop request. Throws fais::InputError when no
/// writer appears in time or the type is not one of FAIS's IDL.
int run_echo(SpyParticipant& spy, Wakeup& wakeup, const EchoOptions& options, std::ostream& out);

}  // namespace fais::spy
