// The run record on Debian's libsqlite3: one prepared statement per table, one transaction per
// cycle, WAL journal. Schema and the reasons for these choices: kernel/RECORD.md.

#include "fais/kernel/run_record.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>
#include <utility>

#include "fais/core/error.hpp"

namespace fais::kernel {
namespace {

namespace fs = std::filesystem;

// Bumped whenever a table or column changes; readable as `pragma user_version`.
constexpr int kSchemaVersion = 2;  // 2: table ignition
// 'FAIS' in `pragma application_id`, so `file` and tools can tell a run record from other SQLite files.
constexpr int kApplicationId = 0x46414953;
// A reader (the sqlite3 shell) can hold a lock briefly; wait rather than fail the cycle.
constexpr int kBusyTimeoutMs = 2000;

constexpr const char* kSchema = R"sql(
CREATE TABLE run(key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);
CREATE TABLE cycle(
  cycle INTEGER PRIMARY KEY, building_damage_score REAL, burnt_ratio REAL,
  buildings_on_fire INTEGER NOT NULL, buildings_burnt_out INTEGER NOT NULL,
  agents_answered INTEGER NOT NULL, agents_idle INTEGER NOT NULL, commands_late INTEGER NOT NULL,
  sense_ms REAL, commands_ms REAL, simulators_ms REAL, merge_ms REAL, total_ms REAL);
CREATE TABLE building_change(
  cycle INTEGER NOT NULL, building INTEGER NOT NULL, fieryness INTEGER NOT NULL, temperature_c REAL);
CREATE INDEX building_change_by_cycle ON building_change(cycle);
CREATE TABLE agent_state(
  cycle INTEGER NOT NULL, agent INTEGER NOT NULL, area INTEGER NOT NULL, x INTEGER NOT NULL,
  y INTEGER NOT NULL, hp INTEGER NOT NULL, damage INTEGER NOT NULL, water_l INTEGER NOT NULL,
  status TEXT NOT NULL);
CREATE INDEX agent_state_by_cycle ON agent_state(cycle);
CREATE TABLE command(
  cycle INTEGER NOT NULL, agent INTEGER NOT NULL, sender TEXT NOT NULL, kind TEXT NOT NULL,
  detail TEXT NOT NULL, accepted INTEGER NOT NULL CHECK (accepted IN (0, 1)), reason TEXT NOT NULL);
CREATE INDEX command_by_cycle ON command(cycle);
CREATE TABLE message(
  cycle INTEGER NOT NULL, sender INTEGER NOT NULL, channel INTEGER NOT NULL, bytes INTEGER NOT NULL,
  fate TEXT NOT NULL, receivers INTEGER NOT NULL, delivered INTEGER NOT NULL,
  dropped_output INTEGER NOT NULL);
CREATE INDEX message_by_cycle ON message(cycle);
CREATE TABLE event(cycle INTEGER NOT NULL, kind TEXT NOT NULL, subject INTEGER NOT NULL, detail TEXT NOT NULL);
CREATE INDEX event_by_cycle ON event(cycle);
CREATE TABLE ignition(
  cycle INTEGER NOT NULL, building INTEGER NOT NULL, cause TEXT NOT NULL, source INTEGER NOT NULL);
CREATE INDEX ignition_by_cycle ON ignition(cycle);
)sql";

// The per-cycle tables and the columns dump_cycle_tables() compares: everything but timings and
// the writer identity, which differ between two runs of the same seed.
struct DumpedTable {
  const char* name;
  const char* columns;
};
constexpr std::array<DumpedTable, 7> kDumpedTables{{
    {"cycle", "cycle, building_damage_score, burnt_ratio, buildings_on_fire, buildings_burnt_out, "
              "agents_answered, agents_idle, commands_late"},
    {"building_change", "cycle, building, fieryness, temperature_c"},
    {"agent_state", "cycle, agent, area, x, y, hp, damage, water_l, status"},
    {"command", "cycle, agent, kind, detail, accepted, reason"},
    {"message", "cycle, sender, channel, bytes, fate, receivers, delivered, dropped_output"},
    {"event", "cycle, kind, subject, detail"},
    {"ignition", "cycle, building, cause, source"},
}};

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw Error(file.string() + ": run record: " + what);
}

[[noreturn]] void fail_sqlite(const fs::path& file, sqlite3* db, const std::string& what) {
  fail(file, what + ": " + (db != nullptr ? sqlite3_errmsg(db) : "out of memory"));
}

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;

struct StmtFinalizer {
  void operator()(sqlite3_stmt* stmt) const { sqlite3_finalize(stmt); }
};
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalizer>;

// SQLite stores NaN as NULL; a NULL REAL reads back as NaN, so a double round-trips.
int bind_value(sqlite3_stmt* stmt, int index, double value) {
  return std::isnan(value) ? sqlite3_bind_null(stmt, index) : sqlite3_bind_double(stmt, index, value);
}
int bind_value(sqlite3_stmt* stmt, int index, int value) { return sqlite3_bind_int(stmt, index, value); }
int bind_value(sqlite3_stmt* stmt, int index, bool value) { return sqlite3_bind_int(stmt, index, value ? 1 : 0); }
// SQLITE_STATIC: the statement is stepped and its bindings cleared before the string can change.
int bind_value(sqlite3_stmt* stmt, int index, const std::string& value) {
  return sqlite3_bind_text(stmt, index, value.data(), static_cast<int>(value.size()), SQLITE_STATIC);
}

Db open_read_only(const fs::path& file) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) fail_sqlite(file, db.get(), "cannot open for reading");
  sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
  return db;
}

void exec(sqlite3* db, const fs::path& file, const char* sql) {
  if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail_sqlite(file, db, sql);
}

Stmt prepare(sqlite3* db, const fs::path& file, const std::string& sql) {
  sqlite3_stmt* raw = nullptr;
  const int rc = sqlite3_prepare_v3(db, sql.c_str(), -1, SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
  Stmt stmt(raw);
  if (rc != SQLITE_OK) fail_sqlite(file, db, "cannot prepare " + sql);
  return stmt;
}

// Runs a query and calls on_row(stmt) for each result row.
template <class OnRow>
void for_each_row(sqlite3* db, const fs::path& file, const std::string& sql, OnRow&& on_row) {
  const Stmt stmt = prepare(db, file, sql);
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(stmt.get())) == SQLITE_ROW) on_row(stmt.get());
  if (rc != SQLITE_DONE) fail_sqlite(file, db, sql);
}

// Reads the columns of one result row left to right; braced initialisation keeps that order.
class Columns {
public:
  explicit Columns(sqlite3_stmt* stmt) : stmt_(stmt) {}
  int i32() { return sqlite3_column_int(stmt_, next_++); }
  std::int64_t i64() { return sqlite3_column_int64(stmt_, next_++); }
  bool flag() { return sqlite3_column_int(stmt_, next_++) != 0; }
  double real() {
    const int at = next_++;
    if (sqlite3_column_type(stmt_, at) == SQLITE_NULL) return std::numeric_limits<double>::quiet_NaN();
    return sqlite3_column_double(stmt_, at);
  }
  std::string text() {
    const int at = next_++;
    const auto* chars = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, at));
    return chars != nullptr ? std::string(chars, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, at))) : "";
  }

private:
  sqlite3_stmt* stmt_;
  int next_ = 0;
};

template <class Row, class Make>
std::vector<Recorded<Row>> read_table(const fs::path& file, const char* table, const char* columns, Make make) {
  const Db db = open_read_only(file);
  std::vector<Recorded<Row>> rows;
  const std::string sql = std::string("SELECT cycle, ") + columns + " FROM " + table + " ORDER BY cycle, rowid";
  for_each_row(db.get(), file, sql, [&](sqlite3_stmt* stmt) {
    Columns c(stmt);
    const int cycle = c.i32();
    rows.push_back({cycle, make(c)});
  });
  return rows;
}

// Canonical text of one value: integers and shortest round-trip reals as digits, text quoted.
void append_value(std::string& out, sqlite3_stmt* stmt, int at) {
  switch (sqlite3_column_type(stmt, at)) {
  case SQLITE_INTEGER:
    out += std::to_string(sqlite3_column_int64(stmt, at));
    break;
  case SQLITE_FLOAT: {
    std::array<char, 32> digits{};
    const auto end = std::to_chars(digits.data(), digits.data() + digits.size(), sqlite3_column_double(stmt, at));
    out.append(digits.data(), end.ptr);
    break;
  }
  case SQLITE_NULL:
    out += "NULL";
    break;
  default: {
    const auto* chars = reinterpret_cast<const char*>(sqlite3_column_text(stmt, at));
    const std::string_view text(chars != nullptr ? chars : "", static_cast<std::size_t>(sqlite3_column_bytes(stmt, at)));
    out += '"';
    for (const char ch : text) {
      if (ch == '"' || ch == '\\') out += '\\';
      if (ch == '\n') {
        out += "\\n";
        continue;
      }
      out += ch;
    }
    out += '"';
  }
  }
}

}  // namespace

struct RunRecord::Impl {
  fs::path file;
  Db db; // declared before the statements so that they are finalised first
  Stmt begin, commit, run, cycle, building_change, agent_state, command, message, event, ignition;
  std::optional<int> open_cycle;

  ~Impl() {
    try {
      close();
    } catch (...) {  // a destructor must not throw; close() is the way to see a failure
    }
  }

  void require_open_cycle(const char* operation) const {
    if (!db) fail(file, std::string(operation) + " after close");
    if (!open_cycle) fail(file, std::string(operation) + " outside a cycle (call begin_cycle first)");
  }

  // Binds values to ?1, ?2, ... in order, runs the statement and leaves it ready for the next.
  template <class... Values>
  void execute(sqlite3_stmt* stmt, const char* what, const Values&... values) {
    int index = 0;
    int rc = SQLITE_OK;
    ((rc = rc == SQLITE_OK ? bind_value(stmt, ++index, values) : rc), ...);
    if (rc == SQLITE_OK) rc = sqlite3_step(stmt);
    const std::string error = rc == SQLITE_DONE ? "" : sqlite3_errmsg(db.get());
    sqlite3_reset(stmt);
    sqlite3_clear_bindings(stmt);
    if (rc != SQLITE_DONE) fail(file, std::string(what) + ": " + error);
  }

  void commit_open() {
    const int rc = sqlite3_step(commit.get());
    const std::string error = rc == SQLITE_DONE ? "" : sqlite3_errmsg(db.get());
    sqlite3_reset(commit.get());
    // A failed COMMIT may have rolled back (disk full) or left the transaction open (busy); only
    // in the second case is there still something to commit later.
    if (rc == SQLITE_DONE || sqlite3_get_autocommit(db.get()) != 0) open_cycle.reset();
    if (rc != SQLITE_DONE) fail(file, "commit of cycle: " + error);
  }

  void close() {
    if (!db) return;
    std::string failure;
    if (open_cycle) {
      try {
        commit_open();
      } catch (const Error& e) {
        failure = e.what();
      }
    }
    for (Stmt* stmt : {&begin, &commit, &run, &cycle, &building_change, &agent_state, &command, &message, &event, &ignition}) {
      stmt->reset();
    }
    // Back to a rollback journal: the finished record is one self-contained file. This needs the
    // only connection; if a reader is still open the file stays in WAL mode, which is harmless.
    sqlite3_busy_timeout(db.get(), 0);
    sqlite3_exec(db.get(), "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
    db.reset();
    open_cycle.reset();
    if (!failure.empty()) throw Error(failure);
  }
};

RunRecord::RunRecord(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RunRecord::RunRecord(RunRecord&&) noexcept = default;
RunRecord& RunRecord::operator=(RunRecord&&) noexcept = default;
RunRecord::~RunRecord() = default;

RunRecord::Impl& RunRecord::impl(const char* operation) const {
  if (!impl_) throw Error(std::string("run record: ") + operation + " on a moved-from RunRecord");
  if (!impl_->db) fail(impl_->file, std::string(operation) + " after close");
  return *impl_;
}

RunRecord RunRecord::create(const fs::path& file) {
  std::error_code ignored;
  if (fs::exists(file, ignored)) fail(file, "already exists");
  for (const char* suffix : {"-wal", "-shm", "-journal"}) {
    fs::path leftover = file;
    leftover += suffix;
    if (fs::exists(leftover, ignored)) fail(file, "a leftover " + leftover.filename().string() + " exists");
  }
  // O_EXCL makes "does not exist yet" and "create it" one step: two kernels cannot share a file.
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int error = errno;
    fail(file, error == EEXIST ? std::string("already exists") : "cannot create: " + std::string(std::strerror(error)));
  }
  ::close(fd);

  auto impl = std::make_unique<Impl>();
  impl->file = file;
  try {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr);
    impl->db.reset(raw);
    if (rc != SQLITE_OK) fail_sqlite(file, raw, "cannot open");
    sqlite3* db = raw;
    sqlite3_busy_timeout(db, kBusyTimeoutMs);
    // Setting up a new, empty file needs no fsync: a crash here loses nothing recorded.
    exec(db, file, "PRAGMA synchronous=OFF");
    // WAL: readers never block the per-cycle commit and see only committed cycles.
    exec(db, file, "PRAGMA journal_mode=WAL");
    exec(db, file, "BEGIN");
    exec(db, file, ("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
    exec(db, file, ("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
    exec(db, file, kSchema);
    exec(db, file, "COMMIT");
    // NORMAL in WAL mode: every commit survives a crash of the process, and fsync happens only
    // at checkpoints (RECORD.md, "Durability and speed").
    exec(db, file, "PRAGMA synchronous=NORMAL");
    impl->begin = prepare(db, file, "BEGIN IMMEDIATE");
    impl->commit = prepare(db, file, "COMMIT");
    impl->run = prepare(db, file, "INSERT OR REPLACE INTO run(key, value) VALUES(?, ?)");
    impl->cycle = prepare(db, file, "INSERT INTO cycle VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    impl->building_change = prepare(db, file, "INSERT INTO building_change VALUES(?, ?, ?, ?)");
    impl->agent_state = prepare(db, file, "INSERT INTO agent_state VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
    impl->command = prepare(db, file, "INSERT INTO command VALUES(?, ?, ?, ?, ?, ?, ?)");
    impl->message = prepare(db, file, "INSERT INTO message VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
    impl->event = prepare(db, file, "INSERT INTO event VALUES(?, ?, ?, ?)");
    impl->ignition = prepare(db, file, "INSERT INTO ignition VALUES(?, ?, ?, ?)");
  } catch (...) {
    impl.reset();
    // Only what this call created: the leftovers were checked absent above.
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      fs::path created = file;
      created += suffix;
      fs::remove(created, ignored);
    }
    throw;
  }
  return RunRecord(std::move(impl));
}

const fs::path& RunRecord::file() const {
  if (!impl_) throw Error("run record: file on a moved-from RunRecord");
  return impl_->file;
}

void RunRecord::set_run(const std::string& key, const std::string& value) {
  Impl& self = impl("set_run");
  self.execute(self.run.get(), "set_run", key, value);
}

void RunRecord::begin_cycle(int cycle) {
  Impl& self = impl("begin_cycle");
  if (self.open_cycle) {
    fail(self.file, "begin_cycle(" + std::to_string(cycle) + ") while cycle " + std::to_string(*self.open_cycle) +
                        " is open (call commit_cycle first)");
  }
  self.execute(self.begin.get(), "begin_cycle");
  self.open_cycle = cycle;
}

std::optional<int> RunRecord::open_cycle() const { return impl_ ? impl_->open_cycle : std::nullopt; }

void RunRecord::add_cycle(const CycleRow& row) {
  Impl& self = impl("add_cycle");
  self.require_open_cycle("add_cycle");
  if (row.cycle != *self.open_cycle) {
    fail(self.file, "add_cycle for cycle " + std::to_string(row.cycle) + " while cycle " +
                        std::to_string(*self.open_cycle) + " is open");
  }
  self.execute(self.cycle.get(), "add_cycle", row.cycle, row.building_damage_score, row.burnt_ratio,
               row.buildings_on_fire, row.buildings_burnt_out, row.agents_answered, row.agents_idle,
               row.commands_late, row.sense_ms, row.commands_ms, row.simulators_ms, row.merge_ms, row.total_ms);
}

void RunRecord::add_building_change(const BuildingChangeRow& row) {
  Impl& self = impl("add_building_change");
  self.require_open_cycle("add_building_change");
  self.execute(self.building_change.get(), "add_building_change", *self.open_cycle, row.building, row.fieryness,
               row.temperature_c);
}

void RunRecord::add_agent_state(const AgentStateRow& row) {
  Impl& self = impl("add_agent_state");
  self.require_open_cycle("add_agent_state");
  self.execute(self.agent_state.get(), "add_agent_state", *self.open_cycle, row.agent, row.area, row.x, row.y,
               row.hp, row.damage, row.water_l, row.status);
}

void RunRecord::add_command(const CommandRow& row) {
  Impl& self = impl("add_command");
  self.require_open_cycle("add_command");
  self.execute(self.command.get(), "add_command", *self.open_cycle, row.agent, row.sender, row.kind, row.detail,
               row.accepted, row.reason);
}

void RunRecord::add_message(const MessageRow& row) {
  Impl& self = impl("add_message");
  self.require_open_cycle("add_message");
  self.execute(self.message.get(), "add_message", *self.open_cycle, row.sender, row.channel, row.bytes, row.fate,
               row.receivers, row.delivered, row.dropped_output);
}

void RunRecord::add_event(const EventRow& row) {
  Impl& self = impl("add_event");
  self.require_open_cycle("add_event");
  self.execute(self.event.get(), "add_event", *self.open_cycle, row.kind, row.subject, row.detail);
}

void RunRecord::add_ignition(int cycle, const IgnitionRow& row) {
  Impl& self = impl("add_ignition");
  self.require_open_cycle("add_ignition");
  if (cycle < 0 || cycle > *self.open_cycle) {
    fail(self.file, "add_ignition for cycle " + std::to_string(cycle) + " while cycle " +
                        std::to_string(*self.open_cycle) + " is open");
  }
  self.execute(self.ignition.get(), "add_ignition", cycle, row.building, row.cause, row.source);
}

void RunRecord::commit_cycle() {
  Impl& self = impl("commit_cycle");
  self.require_open_cycle("commit_cycle");
  self.commit_open();
}

void RunRecord::close() {
  if (!impl_) throw Error("run record: close on a moved-from RunRecord");
  impl_->close();
}

std::map<std::string, std::string> RunRecord::read_run(const fs::path& file) {
  const Db db = open_read_only(file);
  std::map<std::string, std::string> run;
  for_each_row(db.get(), file, "SELECT key, value FROM run", [&](sqlite3_stmt* stmt) {
    Columns c(stmt);
    std::string key = c.text();
    run[std::move(key)] = c.text();
  });
  return run;
}

std::vector<CycleRow> RunRecord::read_cycles(const fs::path& file) {
  const Db db = open_read_only(file);
  std::vector<CycleRow> rows;
  for_each_row(db.get(), file, "SELECT * FROM cycle ORDER BY cycle", [&](sqlite3_stmt* stmt) {
    Columns c(stmt);
    rows.push_back(CycleRow{c.i32(), c.real(), c.real(), c.i32(), c.i32(), c.i32(), c.i32(), c.i32(), c.real(),
                            c.real(), c.real(), c.real(), c.real()});
  });
  return rows;
}

std::vector<Recorded<BuildingChangeRow>> RunRecord::read_building_changes(const fs::path& file) {
  return read_table<BuildingChangeRow>(file, "building_change", "building, fieryness, temperature_c", [](Columns& c) {
    return BuildingChangeRow{c.i32(), c.i32(), c.real()};
  });
}

std::vector<Recorded<AgentStateRow>> RunRecord::read_agent_states(const fs::path& file) {
  return read_table<AgentStateRow>(file, "agent_state", "agent, area, x, y, hp, damage, water_l, status",
                                   [](Columns& c) {
                                     return AgentStateRow{c.i32(), c.i32(), c.i32(), c.i32(),
                                                          c.i32(), c.i32(), c.i32(), c.text()};
                                   });
}

std::vector<Recorded<CommandRow>> RunRecord::read_commands(const fs::path& file) {
  return read_table<CommandRow>(file, "command", "agent, sender, kind, detail, accepted, reason", [](Columns& c) {
    return CommandRow{c.i32(), c.text(), c.text(), c.text(), c.flag(), c.text()};
  });
}

std::vector<Recorded<MessageRow>> RunRecord::read_messages(const fs::path& file) {
  return read_table<MessageRow>(file, "message", "sender, channel, bytes, fate, receivers, delivered, dropped_output",
                                [](Columns& c) {
                                  return MessageRow{c.i32(), c.i32(), c.i32(), c.text(), c.i32(), c.i32(), c.i32()};
                                });
}

std::vector<Recorded<EventRow>> RunRecord::read_events(const fs::path& file) {
  return read_table<EventRow>(file, "event", "kind, subject, detail",
                              [](Columns& c) { return EventRow{c.text(), c.i32(), c.text()}; });
}

std::vector<Recorded<IgnitionRow>> RunRecord::read_ignitions(const fs::path& file) {
  return read_table<IgnitionRow>(file, "ignition", "building, cause, source",
                                 [](Columns& c) { return IgnitionRow{c.i32(), c.text(), c.i32()}; });
}

RecordCounts RunRecord::count_rows(const fs::path& file) {
  const Db db = open_read_only(file);
  RecordCounts counts;
  // One statement, so the counts come from one snapshot even while a run is writing.
  for_each_row(db.get(), file,
               "SELECT (SELECT count(*) FROM run), (SELECT count(*) FROM cycle), "
               "(SELECT count(*) FROM building_change), (SELECT count(*) FROM agent_state), "
               "(SELECT count(*) FROM command), (SELECT count(*) FROM message), (SELECT count(*) FROM event), "
               "(SELECT count(*) FROM ignition)",
               [&](sqlite3_stmt* stmt) {
                 Columns c(stmt);
                 counts = RecordCounts{c.i64(), c.i64(), c.i64(), c.i64(), c.i64(), c.i64(), c.i64(), c.i64()};
               });
  return counts;
}

std::string RunRecord::dump_cycle_tables(const fs::path& file) {
  const Db db = open_read_only(file);
  std::string out;
  // A read transaction: every table from the same snapshot.
  exec(db.get(), file, "BEGIN");
  for (const DumpedTable& table : kDumpedTables) {
    out += std::string("[") + table.name + "] " + table.columns + "\n";
    const std::string sql = std::string("SELECT ") + table.columns + " FROM " + table.name + " ORDER BY " + table.columns;
    for_each_row(db.get(), file, sql, [&](sqlite3_stmt* stmt) {
      const int columns = sqlite3_column_count(stmt);
      for (int at = 0; at < columns; ++at) {
        if (at > 0) out += '|';
        append_value(out, stmt, at);
      }
      out += '\n';
    });
  }
  exec(db.get(), file, "COMMIT");
  return out;
}

}  // namespace fais::kernel
