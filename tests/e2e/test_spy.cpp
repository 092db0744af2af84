// fais_spy against a running system (gis, kernel, firesim and one scripted brigade on maps/test,
// on the test's private domain): `list --json` shows every topic of the topic table with its
// type and QoS kind, and `echo` decodes samples (nested structs, enums by name, sequences of
// structs and of a typedef, keyed transient-local topics). Also its exits for an unknown topic
// and for bad flags.

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "e2e.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using fais::launch::Process;
using fais_test::lines_of;
using fais_test::read_file;
using Json = nlohmann::json;

constexpr int kThinkTimeMs = 200;        // realtime cycles: the run lasts while the spy looks at it
constexpr int kFire = 248;                // maps/test/map/scenario.xml: the scenario's one fire

struct TopicRow {
  std::string name;
  std::string type;  ///< without the fais::msg:: module
  std::string qos;   ///< kLatest, kEntityState or kEvents
};

/// The topic table of common/transport, read from its source, so that a topic added there is
/// checked here without anyone remembering to.
std::vector<TopicRow> topic_table() {
  const std::string text = read_file(std::filesystem::path(FAIS_SOURCE_DIR) / "common/transport/include/fais/transport/topics.hpp");
  const std::regex row(
      R"re(template <> struct TopicTraits<msg::(\w+)> \{\s*static constexpr std::string_view kName = "([^"]+)";\s*static constexpr QosKind kQos = QosKind::(\w+);)re");
  std::vector<TopicRow> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), row); it != std::sregex_iterator(); ++it) {
    out.push_back({(*it)[2], (*it)[1], (*it)[3]});
  }
  // Every specialisation must have been understood, or a changed layout would hide a topic.
  std::size_t specialisations = 0;
  for (auto at = text.find("template <> struct TopicTraits<"); at != std::string::npos; at = text.find("template <> struct TopicTraits<", at + 1)) {
    ++specialisations;
  }
  INFO("topics.hpp: " << specialisations << " TopicTraits specialisations, " << out.size() << " parsed");
  REQUIRE(specialisations >= 16);
  REQUIRE(out.size() == specialisations);
  return out;
}

/// What a failed wait shows besides the spy's stderr (the logs of the system, read then).
using Context = std::function<std::string()>;

/// One fais_spy run: stdout to <tag>.out, stderr to <tag>.err (a shell exec, so the pid is the
/// spy's own), optionally under a prefix such as strace.
class Spy {
public:
  Spy(const fais_test::ScratchDir& dir, const std::string& tag, const std::vector<std::string>& args,
      const std::vector<std::string>& prefix = {}, Context context = {})
      : out_(dir / (tag + ".out")), err_(dir / (tag + ".err")), context_(std::move(context)),
        process_(tag, argv(args, prefix), out_) {}

  Process& process() { return process_; }
  std::string out() const { return read_file(out_); }
  std::string err() const { return read_file(err_); }
  /// Waits for the spy to end; fails the test at the deadline.
  fais::launch::ExitStatus finish(Clock::duration timeout = 60s) {
    const auto exit = process_.wait_until(Clock::now() + timeout);
    INFO("fais_spy " << process_.name() << " still running after the deadline; stderr:\n" << err() << (context_ ? context_() : ""));
    REQUIRE(exit.has_value());
    return *exit;
  }
  /// Requires a 0 exit, showing stderr otherwise.
  void require_ok(Clock::duration timeout = 60s) {
    const auto exit = finish(timeout);
    INFO("fais_spy " << process_.name() << " " << exit.describe() << "; stderr:\n" << err() << (context_ ? context_() : ""));
    REQUIRE(exit.ok());
  }
  /// Waits until stdout holds a whole line, pausing on the process between looks.
  bool wait_for_line(Clock::time_point deadline) {
    for (;;) {
      if (out().find('\n') != std::string::npos) return true;
      if (Clock::now() >= deadline) return false;
      if (process_.wait_until(Clock::now() + 50ms)) return out().find('\n') != std::string::npos;
    }
  }

private:
  std::vector<std::string> argv(const std::vector<std::string>& args, const std::vector<std::string>& prefix) const {
    std::vector<std::string> out = {"/bin/sh", "-c", "exec \"$@\" 2>\"$0\"", err_.string()};
    out.insert(out.end(), prefix.begin(), prefix.end());
    out.emplace_back(FAIS_SPY_EXE);
    out.insert(out.end(), args.begin(), args.end());
    return out;
  }

  std::filesystem::path out_;
  std::filesystem::path err_;
  Context context_;
  Process process_;
};

/// Every line of `text` as JSON; fails the test on a line that is not.
std::vector<Json> json_lines(const std::string& text) {
  std::vector<Json> out;
  for (const auto& line : lines_of(text)) {
    INFO("line: " << line);
    Json j;
    REQUIRE_NOTHROW(j = Json::parse(line));
    REQUIRE(j.is_object());
    out.push_back(std::move(j));
  }
  return out;
}

/// gis, firesim, kernel (real-time cycles of kThinkTimeMs) and one scripted brigade on maps/test.
class System {
public:
  System()
      : dir_("spy"), domain_(std::to_string(fais_test::private_domain())), map_(fais_test::bundled_map("test")),
        gis_("gis", {FAIS_GIS_EXE, "--map", map_.string(), "--domain", domain_}, dir_ / "gis.log"),
        firesim_("firesim", {FAIS_FIRESIM_EXE, "--map", map_.string(), "--domain", domain_}, dir_ / "firesim.log"),
        kernel_("kernel",
                {FAIS_KERNEL_EXE, "--map", map_.string(), "--domain", domain_, "--cycles", "1000", "--mode", "realtime",
                 "--think-time", std::to_string(kThinkTimeMs), "--simulators", "1", "--expect-agents", "1", "--start-timeout",
                 "60000", "--record", (dir_ / "run.sqlite").string(), "--summary", (dir_ / "summary.json").string()},
                dir_ / "kernel.log"),
        brigade_("brigade",
                 {FAIS_SCRIPTED_AGENT_EXE, "--domain", domain_, "--seed", "1", "--report", (dir_ / "brigade.json").string()},
                 dir_ / "brigade.log") {}
  ~System() {
    brigade_.stop(1000ms);
    kernel_.stop(2000ms);
    firesim_.stop(1000ms);
    gis_.stop(1000ms);
  }
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const fais_test::ScratchDir& dir() const { return dir_; }
  const std::string& domain() const { return domain_; }
  const std::filesystem::path& map() const { return map_; }
  std::string logs() const {
    std::string out = "domain " + domain_ + ", folder " + dir_.path().string() + "\n";
    for (const char* name : {"gis", "firesim", "kernel", "brigade"}) {
      out += std::string(name) + ".log:\n" + fais_test::read_file(dir_ / (std::string(name) + ".log")) + "\n";
    }
    return out;
  }

private:
  fais_test::ScratchDir dir_;
  std::string domain_;
  std::filesystem::path map_;
  Process gis_;
  Process firesim_;
  Process kernel_;
  Process brigade_;
};


TEST_CASE("fais_spy lists every topic of the table with its type and echoes a running system's samples", "[e2e][spy]") {
  REQUIRE(std::filesystem::exists("/usr/bin/strace"));  // installed by launch/bootstrap.sh
  const auto table = topic_table();
  System run;
  const auto& dir = run.dir();
  const std::vector<std::string> on = {"--domain", run.domain()};
  const Context logs = [&] { return run.logs(); };
  // A spy on the run's domain; stdout and stderr in the run's folder.
  auto spy = [&](const std::string& tag, std::vector<std::string> args, const std::vector<std::string>& prefix = {}) {
    args.insert(args.end(), on.begin(), on.end());
    return Spy(dir, tag, args, prefix, logs);
  };

  // Scores: the run is cycling (this waits out its start-up), and three consecutive cycles arrive
  // as JSON lines, each with its header.
  {
    Spy scores = spy("scores", {"echo", "kernel/score", "--count", "3", "--wait", "60"});
    scores.require_ok(90s);
    const auto score = json_lines(scores.out());
    REQUIRE(score.size() == 3);
    for (std::size_t i = 0; i < score.size(); ++i) {
      INFO(score[i].dump());
      REQUIRE(score[i]["header"]["cycle"].is_number_integer());
      CHECK(score[i]["header"]["sender"] == "kernel");
      if (i > 0) CHECK(score[i]["header"]["cycle"].get<int>() == score[i - 1]["header"]["cycle"].get<int>() + 1);
      REQUIRE(score[i]["building_damage_score"].is_number());
      CHECK(score[i]["building_damage_score"].get<double>() >= 0.0);
      CHECK(score[i]["building_damage_score"].get<double>() <= 1.0);
      CHECK(score[i]["buildings_on_fire"].is_number_integer());
    }
  }

  // A late joiner gets the gis's transient-local map info.
  {
    Spy info = spy("map_info", {"echo", "gis/map_info", "--count", "1"});
    info.require_ok();
    const auto map_info = json_lines(info.out());
    REQUIRE(map_info.size() == 1);
    INFO(map_info[0].dump());
    CHECK(map_info[0]["name"] == run.map().filename().string());
    CHECK(map_info[0]["header"]["cycle"] == 0);
    CHECK(map_info[0]["header"]["sender"] == "gis");
    CHECK(map_info[0]["extent"]["x"].get<int>() > 0);
    CHECK(map_info[0]["extent"]["y"].get<int>() > 0);
  }

  // Sequences of nested structs with enums, and sequences of a typedef.
  {
    Spy scenario = spy("scenario", {"echo", "gis/scenario", "--count", "1"});
    scenario.require_ok();
    const auto scen = json_lines(scenario.out());
    REQUIRE(scen.size() == 1);
    INFO(scen[0].dump());
    CHECK(scen[0]["fires"] == Json::array({kFire}));
    REQUIRE(scen[0]["agents"].is_array());
    REQUIRE_FALSE(scen[0]["agents"].empty());
    std::set<std::string> kinds;
    for (const auto& a : scen[0]["agents"]) kinds.insert(a["kind"].get<std::string>());
    CHECK(kinds == std::set<std::string>{"AGENT_KIND_FIRE_BRIGADE", "AGENT_KIND_FIRE_STATION"});
    CHECK(scen[0]["fire_station_added"].is_boolean());
  }

  // Every building instance of a keyed transient-local topic, as many as gis/status announces.
  {
    Spy status = spy("status", {"echo", "gis/status", "--count", "1"});
    status.require_ok();
    const auto gis_status = json_lines(status.out());
    REQUIRE(gis_status.size() == 1);
    CHECK(gis_status[0]["state"] == "GIS_STATE_READY");
    const int buildings = gis_status[0]["building_count"].get<int>();
    REQUIRE(buildings > 1);  // one instance per building: all of them, not just the last written
    Spy building = spy("buildings", {"echo", "gis/building", "--count", std::to_string(buildings)});
    building.require_ok();
    std::set<int> ids;
    for (const auto& b : json_lines(building.out())) {
      ids.insert(b["id"].get<int>());
      REQUIRE(b["edges"].is_array());
      REQUIRE_FALSE(b["edges"].empty());
      CHECK(b["edges"][0]["start"]["x"].is_number_integer());
    }
    CHECK(static_cast<int>(ids.size()) == buildings);
  }

  // A spy echoing kernel/cycle stays up while another lists, so its own reader is listed too.
  Spy cycles = spy("cycles", {"echo", "kernel/cycle", "--duration", "60"});
  REQUIRE(cycles.wait_for_line(Clock::now() + 30s));
  Spy list = spy("list", {"list", "--json", "--duration", "3"},
                 {"/usr/bin/strace", "-f", "-qq", "-e", "trace=sendto,sendmsg", "-o", (dir / "list.trace").string()});
  list.require_ok();
  // SIGTERM is a normal end for echo.
  CHECK(cycles.process().stop(2000ms).ok());

  const auto records = json_lines(list.out());
  std::set<std::string> participants;
  std::vector<Json> endpoints;
  for (const auto& r : records) {
    if (r["kind"] == "participant") {
      participants.insert(r["name"].get<std::string>());
    } else {
      REQUIRE((r["kind"] == "writer" || r["kind"] == "reader"));
      endpoints.push_back(r);
    }
  }
  for (const char* name : {"gis", "firesim", "kernel", "scripted_agent", "fais_spy"}) {
    INFO("participant " << name);
    CHECK(participants.contains(name));
  }
  std::map<std::string, const TopicRow*> by_name;
  for (const auto& row : table) by_name[row.name] = &row;
  for (const auto& row : table) {
    INFO("topic " << row.name);
    const Json* writer = nullptr;
    for (const auto& e : endpoints) {
      if (e["kind"] == "writer" && e["topic"] == row.name) writer = &e;
    }
    REQUIRE(writer != nullptr);
    CHECK((*writer)["type"] == "fais::msg::" + row.type);
    CHECK((*writer)["reliability"] == "reliable");
    CHECK((*writer)["durability"] == (row.qos == "kEvents" ? "volatile" : "transient_local"));
  }
  for (const auto& e : endpoints) {
    INFO(e.dump());
    const auto topic = e["topic"].get<std::string>();
    REQUIRE(by_name.contains(topic));  // nobody uses a topic outside the table
    CHECK(e["type"] == "fais::msg::" + by_name.at(topic)->type);
    CHECK(e["type_information"] == false);  // G13: Cyclone would reject the endpoint
  }
  const Json* spy_reader = nullptr;
  for (const auto& e : endpoints) {
    if (e["kind"] == "reader" && e["topic"] == "kernel/cycle" && e["participant"] == "fais_spy") spy_reader = &e;
  }
  REQUIRE(spy_reader != nullptr);
  CHECK((*spy_reader)["type_object"] == false);
  CHECK((*spy_reader)["reliability"] == "reliable");
  CHECK((*spy_reader)["durability"] == "volatile");

  // The cycles spy decoded enums by name.
  const auto cycle = json_lines(cycles.out());
  REQUIRE_FALSE(cycle.empty());
  for (const auto& c : cycle) {
    INFO(c.dump());
    REQUIRE(c["phase"].is_string());
    CHECK(c["phase"].get<std::string>().starts_with("CYCLE_PHASE_"));
    CHECK(c["think_time_ms"] == kThinkTimeMs);
  }

  // The spy's participant sent to loopback only.
  const auto sent = fais_test::send_destinations(read_file(dir / "list.trace"));
  REQUIRE(sent.contains("127.0.0.1"));
  for (const auto& [address, count] : sent) {
    INFO(count << " send(s) to " << address);
    CHECK(address == "127.0.0.1");
  }

  // The table form names the topics too.
  // As long as the JSON list above: under load (the first test of a CI run, beside another) one
  // second was not always enough to discover every participant.
  Spy table_list = spy("table", {"list", "--duration", "3"});
  table_list.require_ok();
  const std::string text = table_list.out();
  CHECK(text.find("kernel/score") != std::string::npos);
  CHECK(text.find("fais::msg::Score") != std::string::npos);
  CHECK(text.find("transient_local") != std::string::npos);
}

TEST_CASE("fais_spy echo of a topic nobody writes exits 2 with one line naming the topic", "[e2e][spy]") {
  const fais_test::ScratchDir dir("spy_unknown");
  Spy spy(dir, "unknown", {"echo", "no/such_topic", "--duration", "1", "--domain", std::to_string(fais_test::private_domain())});
  const auto exit = spy.finish(30s);
  const auto err = lines_of(spy.err());
  INFO("stderr:\n" << spy.err() << "stdout:\n" << spy.out());
  CHECK(exit.code == 2);
  REQUIRE(err.size() == 1);
  CHECK(err[0].find("no/such_topic") != std::string::npos);
  CHECK(spy.out().empty());
}

TEST_CASE("fais_spy refuses bad flags and an unknown domain with exit 2", "[e2e][spy]") {
  const fais_test::ScratchDir dir("spy_flags");
  const std::string domain = std::to_string(fais_test::private_domain());
  // Children inherit this process's environment: without FAIS_DOMAIN the spy must ask for one.
  ::unsetenv("FAIS_DOMAIN");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"echo", "--domain", domain}, "topic"},
      {{"list", "--duration", "0", "--domain", domain}, "--duration"},
      {{"list", "--domain", "999"}, "--domain"},
      {{"peek", "--domain", domain}, "peek"},
      {{"list"}, "--domain"},
  };
  int n = 0;
  for (const auto& [args, named] : cases) {
    Spy spy(dir, "flags" + std::to_string(n++), args);
    const auto exit = spy.finish(30s);
    INFO("fais_spy " << nlohmann::json(args).dump() << "\nstderr:\n" << spy.err());
    CHECK(exit.code == 2);
    CHECK(spy.err().find(named) != std::string::npos);
  }
}

}  // namespace
