#pragma once
// The FAIS station over DDS: its senses (kernel/sense) become agent::Sense (agent/wire.hpp), and
// each cycle's missions are said on the radio within the station's share of the bandwidth. A
// station never moves: its command is a rest with messages. StationNode is the whole process
// (configure, run, stop) and its report; station_main.cpp only parses and calls it.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fais/agent/codec.hpp"
#include "fais/agent/wire.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/msg/agent.h"
#include "fais/transport/node_flags.hpp"

namespace fais::station {

struct StationCommand {
  msg::AgentCommand command;
  std::vector<agent::Mission> unsent;  ///< missions that did not fit the budget
};

/// The station's command in `cycle`: the first `new_missions` of `missions` (all by default) said
/// most valuable first, then the station's own state (so brigades know it is there), then the
/// rest (missions in force said again: station.mission-resay); `subscribe` asks for the radio channel.
StationCommand to_command(EntityId me, int cycle, const std::vector<agent::Mission>& missions, const agent::Channels& channels,
                          bool subscribe, std::size_t new_missions = static_cast<std::size_t>(-1));

/// What `station` is asked on its command line.
struct StationNodeOptions {
  transport::NodeFlags flags;
  std::string team = "fais";            ///< the team whose station this is (fais/teams)
  std::vector<std::string> without;     ///< modules off: traffic, critical, prediction
  int wanted = -1;                      ///< agent id to ask for; -1: any free fire station
  std::filesystem::path map_dir;
  std::filesystem::path config_file;    ///< station/station.cfg
  std::optional<std::uint64_t> seed;
  std::filesystem::path report_file;
  std::filesystem::path cache_dir;      ///< the fire simulator's view-factor cache (prediction's input)
  int timeout_s = 120;                  ///< seconds without a sense before giving up
};
void add_station_options(CLI::App& app, StationNodeOptions& options);

/// The station process: joins the kernel as the scenario's fire station, loads the prediction
/// networks, plans each cycle and says the missions, writes its report.
class StationNode {
public:
  StationNode();
  ~StationNode();
  /// The configs, the networks (a missing or mismatched one is an error here, naming the file),
  /// the join (within the launcher's start deadline), the station.
  void configure(const StationNodeOptions& options);
  /// Each sense to missions until the run ends, the kernel is silent for the timeout, or stop();
  /// then the report (written to the report file when one was named).
  void run();
  /// Makes configure() or run() return soon; from any thread.
  void stop() { stop_.stop(); }
  /// Missions said and left unsaid, the solves, the critical section's cycles, think times.
  nlohmann::json report() const;

private:
  struct State;
  StationNodeOptions options_;
  StopLatch stop_;
  std::unique_ptr<State> state_;
};

}  // namespace fais::station
