#pragma once
// The kernel's run record: one SQLite database per run (run.sqlite in the run folder) with the
// run's options and, per cycle, the score, the phase timings, what changed, and every command and
// message with its fate. The schema is documented table by table in kernel/RECORD.md.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/world.hpp"

namespace fais::kernel {

/// One row of table `cycle`: the score after the cycle and how long each phase took.
struct CycleRow {
  int cycle = 0;
  double building_damage_score = 0; ///< RCRS building damage score, 1 = nothing damaged
  double burnt_ratio = 0;           ///< burnt total floor area / total floor area, 0..1
  int buildings_on_fire = 0;        ///< fieryness 1..3
  int buildings_burnt_out = 0;      ///< fieryness 8
  int agents_answered = 0;          ///< agents whose command arrived before the deadline
  int agents_idle = 0;              ///< agents that sent no command this cycle
  int commands_late = 0;            ///< commands that arrived after the deadline
  double sense_ms = 0;
  double commands_ms = 0;
  double simulators_ms = 0;
  double merge_ms = 0;
  double total_ms = 0;
  friend bool operator==(const CycleRow&, const CycleRow&) = default;
};

/// One row of table `building_change`: a building whose fieryness or temperature changed.
struct BuildingChangeRow {
  EntityId building = kNoEntity;
  int fieryness = 0; ///< 0 unburnt .. 8 burnt out (rcrs-model.md, score)
  double temperature_c = 0;
  friend bool operator==(const BuildingChangeRow&, const BuildingChangeRow&) = default;
};

/// One row of table `agent_state`: where an agent is and what it has after the cycle.
struct AgentStateRow {
  EntityId agent = kNoEntity;
  EntityId area = kNoEntity;
  std::int32_t x = 0; ///< mm, world grid
  std::int32_t y = 0; ///< mm, world grid
  int hp = 0;
  int damage = 0;
  int water_l = 0;
  std::string status; ///< the kernel's word for the agent's state, e.g. "moving", "dead"
  friend bool operator==(const AgentStateRow&, const AgentStateRow&) = default;
};

/// One row of table `command`: a command the kernel received and what it did with it.
struct CommandRow {
  EntityId agent = kNoEntity; ///< the agent the command claims to be from
  std::string sender;         ///< identity of the DDS writer it came on
  std::string kind;           ///< "move", "extinguish", "refill", "rest", "speak", ...
  std::string detail;         ///< the command's arguments as text
  bool accepted = false;
  std::string reason;         ///< why it was rejected; empty when accepted
  friend bool operator==(const CommandRow&, const CommandRow&) = default;
};

/// One row of table `message`: an agent's message and its fate in the comms model.
struct MessageRow {
  EntityId sender = kNoEntity;
  int channel = 0;
  int bytes = 0;           ///< size as sent
  std::string fate;        ///< "delivered", or why it was dropped, e.g. "over_bandwidth"
  int receivers = 0;       ///< receivers it was meant for (in range or subscribed)
  int delivered = 0;       ///< receivers that got it
  int dropped_output = 0;  ///< receivers it was lost for to output noise
  friend bool operator==(const MessageRow&, const MessageRow&) = default;
};

/// One row of table `event`: something that happened to the run rather than in the world.
struct EventRow {
  std::string kind;              ///< "join", "leave", "missing", "restart", "timeout", ...
  EntityId subject = kNoEntity;  ///< the entity it concerns; kNoEntity (-1) when none
  std::string detail;
  friend bool operator==(const EventRow&, const EventRow&) = default;
};

/// One row of table `ignition`: a building that caught fire, and why (rcrs-model.md 1.3, 1.12).
struct IgnitionRow {
  EntityId building = kNoEntity;
  std::string cause;             ///< "scenario", "random", "gas_station", "spread"
  EntityId source = kNoEntity;   ///< the exploding gas station; kNoEntity (-1) otherwise
  friend bool operator==(const IgnitionRow&, const IgnitionRow&) = default;
};

/// A row read back, with the cycle it was recorded in.
template <class Row>
struct Recorded {
  int cycle = 0;
  Row row;
  friend bool operator==(const Recorded&, const Recorded&) = default;
};

/// Number of rows in each table of a run record.
struct RecordCounts {
  std::int64_t run = 0;
  std::int64_t cycle = 0;
  std::int64_t building_change = 0;
  std::int64_t agent_state = 0;
  std::int64_t command = 0;
  std::int64_t message = 0;
  std::int64_t event = 0;
  std::int64_t ignition = 0;
  friend bool operator==(const RecordCounts&, const RecordCounts&) = default;
};

/// Writes one run's record: a SQLite database (WAL journal) that gets one transaction per cycle.
///
/// The protocol per cycle is begin_cycle(c), any number of add_*(), commit_cycle(). What
/// commit_cycle() wrote survives a later crash of the process, and other processes (the sqlite3
/// shell, the read functions below) can read committed cycles while the run goes on; they never
/// see a cycle that is still open. Setup before the first step (agents joining) is cycle 0.
/// set_run() may be called at any time: outside a cycle it is committed at once.
///
/// Owned by the kernel's step thread; not thread-safe. Move-only. Every failure throws
/// fais::Error whose message starts with the file's path. A call out of protocol (add_* outside
/// a cycle, begin_cycle inside one) throws without touching what is recorded. The destructor
/// commits what is open and closes, and never throws; call close() to see a failure.
/// Reads no config keys.
class RunRecord {
public:
  /// Creates `file` (not its folder) with the schema. Throws fais::Error naming the file if it
  /// already exists, a journal of it is left over, or it cannot be created.
  static RunRecord create(const std::filesystem::path& file);

  RunRecord(RunRecord&&) noexcept;
  RunRecord& operator=(RunRecord&&) noexcept;
  RunRecord(const RunRecord&) = delete;
  RunRecord& operator=(const RunRecord&) = delete;
  /// Commits what is open and closes; errors are swallowed (see close()).
  ~RunRecord();

  /// The database file.
  const std::filesystem::path& file() const;

  /// Sets key to value in table `run` (options, seed, map, version, start, end, status),
  /// replacing an earlier value.
  void set_run(const std::string& key, const std::string& value);

  /// Opens cycle `cycle`'s transaction; rows added until commit_cycle() belong to it.
  void begin_cycle(int cycle);
  /// The cycle that is open, if any.
  std::optional<int> open_cycle() const;

  /// Adds the cycle's score and timings; row.cycle must be the open cycle.
  void add_cycle(const CycleRow& row);
  void add_building_change(const BuildingChangeRow& row);
  void add_agent_state(const AgentStateRow& row);
  void add_command(const CommandRow& row);
  void add_message(const MessageRow& row);
  void add_event(const EventRow& row);
  /// A building that caught fire at `cycle`, which may be before the open cycle (the scenario's
  /// fires, cycle 0, come with cycle 1's update) but not after it.
  void add_ignition(int cycle, const IgnitionRow& row);

  /// Commits the open cycle; from now on it survives a crash and readers see it.
  void commit_cycle();

  /// Commits what is open and closes the database, throwing on failure. A second close() does
  /// nothing; any other call after it throws.
  void close();

  // The read side, for tests and tools: each opens `file` read-only, also while a run is
  // writing it, and sees committed cycles only. Each throws fais::Error naming the file.

  /// Table `run` as a map.
  static std::map<std::string, std::string> read_run(const std::filesystem::path& file);
  /// Table `cycle`, by cycle.
  static std::vector<CycleRow> read_cycles(const std::filesystem::path& file);
  /// The per-cycle tables, by cycle and then in the order the rows were added.
  static std::vector<Recorded<BuildingChangeRow>> read_building_changes(const std::filesystem::path& file);
  static std::vector<Recorded<AgentStateRow>> read_agent_states(const std::filesystem::path& file);
  static std::vector<Recorded<CommandRow>> read_commands(const std::filesystem::path& file);
  static std::vector<Recorded<MessageRow>> read_messages(const std::filesystem::path& file);
  static std::vector<Recorded<EventRow>> read_events(const std::filesystem::path& file);
  static std::vector<Recorded<IgnitionRow>> read_ignitions(const std::filesystem::path& file);
  /// Rows per table.
  static RecordCounts count_rows(const std::filesystem::path& file);

  /// A canonical text of the per-cycle tables, for comparing two runs with the same seed: every
  /// table but `run`, rows sorted by all columns, without the timing columns (*_ms) and without
  /// command.sender (a DDS writer identity differs between runs). Equal text = same run.
  static std::string dump_cycle_tables(const std::filesystem::path& file);

private:
  struct Impl;
  explicit RunRecord(std::unique_ptr<Impl> impl);
  Impl& impl(const char* operation) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fais::kernel
