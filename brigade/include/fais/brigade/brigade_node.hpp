#pragma once
// The FAIS brigade over DDS: each of its senses (kernel/sense) becomes an agent::Sense for the
// DDS-free Brigade (agent::from_wire), and each Decision an agent/command, with the brigade's
// feedback said within its share of the map's channels (agent/wire.hpp). BrigadeNode is the whole
// process (configure, run, stop) and its report; brigade_main.cpp only parses and calls it.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fais/agent/codec.hpp"
#include "fais/agent/session.hpp"
#include "fais/agent/wire.hpp"
#include "fais/brigade/brigade.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/msg/agent.h"
#include "fais/transport/node_flags.hpp"

namespace fais::brigade {

using agent::Channels;

/// The command for `decision` in `cycle`, with `feedback` said on the channels: the most useful
/// first on radio (the whole team hears it), and what is left on voice. `subscribe`: ask for the radio channel.
msg::AgentCommand to_command(EntityId me, int cycle, const Decision& decision, const std::vector<agent::Record>& feedback,
                             const Channels& channels, bool subscribe);

/// What `brigade` is asked on its command line.
struct BrigadeNodeOptions {
  transport::NodeFlags flags;
  std::string strategy = "fais";  ///< the team (fais/teams)
  bool with_station = false;      ///< a FAIS station runs: it keeps its share of the radio
  std::filesystem::path station_config;  ///< station/station.cfg, for its own planner
  std::filesystem::path config_file;     ///< brigade/brigade.cfg (fais.brigade.* keys; the map's win)
  std::vector<std::string> without;      ///< its own planner's modules off
  int wanted = -1;                ///< agent id to ask for; -1: any free fire brigade
  std::filesystem::path map_dir;
  std::optional<std::uint64_t> seed;
  std::filesystem::path report_file;
  int timeout_s = 120;            ///< seconds without a sense before giving up
};
void add_brigade_options(CLI::App& app, BrigadeNodeOptions& options);

/// One brigade process: joins the kernel as a fire brigade, thinks each cycle, writes its report.
class BrigadeNode {
public:
  /// `preloaded`: the map a fork server loaded already (null: exec'd, obtain it over DDS).
  explicit BrigadeNode(agent::Preloaded* preloaded);
  ~BrigadeNode();
  /// The map's config, the join (within the launcher's start deadline), the brigade.
  void configure(const BrigadeNodeOptions& options);
  /// Each sense to a command until the run ends, the kernel is silent for the timeout, or
  /// stop(); then the report (written to the report file when one was named).
  void run();
  /// Makes configure() or run() return soon; from any thread.
  void stop() { stop_.stop(); }
  /// The plans followed, the core rules fired, messages decoded and dropped, think times.
  nlohmann::json report() const;

private:
  struct State;
  BrigadeNodeOptions options_;
  agent::Preloaded* preloaded_;
  StopLatch stop_;
  std::unique_ptr<State> state_;
};

}  // namespace fais::brigade
