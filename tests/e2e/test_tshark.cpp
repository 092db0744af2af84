// What tshark sees of a run: a short `fais run --udp-only` (the loopback profile without shared
// memory, which tshark cannot see, toolchain.md G12) inside a network namespace of the test's own,
// captured on that namespace's loopback. Discovery (SEDP) announces each of our topics with its
// fais::msg type, and the capture holds user DATA on them, which the dissector names by the
// writer's topic as learned from SEDP (toolchain.md 9a).
//
// The commands are the README's:
//   tshark -i lo -f udp -w FILE
//   tshark -r FILE -Y 'rtps.sm.wrEntityId == 0x000003c2 && rtps.param.topicName' -T fields -e rtps.param.topicName -e rtps.param.typeName
//   tshark -r FILE -Y 'rtps.sm.id == 0x15 && rtps.issueData && !(rtps.sm.wrEntityId.entityKind >= 0xc0)' -T fields -e rtps.param.topicName

#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <set>
#include <sstream>

#include "e2e.hpp"
#include "netns.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using fais::launch::Process;
using fais_test::read_file;

constexpr int kCycles = 10;

/// SEDP's DCPSPublication writer (RTPS 2.3 table 9.2): its DATA announce every writer's topic and type.
const std::string kPublicationsWriter = "rtps.sm.wrEntityId == 0x000003c2";
/// A frame with user data: a DATA with a payload, and only application-defined writers in the frame
/// (built-in entity kinds are 0xc0 and up), so the topic names of the frame are the user writers'.
const std::string kUserData = "rtps.sm.id == 0x15 && rtps.issueData && !(rtps.sm.wrEntityId.entityKind >= 0xc0)";

/// Runs tshark on a capture file with `args`; returns its stdout.
std::string read_capture(const fais_test::ScratchDir& dir, const std::vector<std::string>& args) {
  static int n = 0;
  const auto out = dir / ("read" + std::to_string(n++) + ".txt");
  std::vector<std::string> argv = {"/bin/sh", "-c", "exec \"$@\" >\"$0\" 2>/dev/null", out.string(), fais_test::find_program("tshark").string(), "-r",
                                   (dir / "capture.pcapng").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  Process tshark("tshark -r", argv);
  const auto exit = tshark.wait_until(Clock::now() + 60s);
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  return read_file(out);
}

/// The comma-separated values of one field of a `-T fields` line.
std::vector<std::string> split(const std::string& field) {
  std::vector<std::string> out;
  std::istringstream in(field);
  for (std::string v; std::getline(in, v, ',');) out.push_back(v);
  return out;
}

}  // namespace

TEST_CASE("tshark on a --udp-only run sees our topics and types in discovery and user DATA on them", "[e2e][tshark]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("tshark");
  const fais_test::Namespace ns("lo");  // before the processes: deleted after they end

  Process capture("tshark", ns.exec({fais_test::find_program("tshark").string(), "-i", "lo", "-f", "udp", "-w", (dir / "capture.pcapng").string()}),
                  dir / "tshark.log");
  // tshark says so once dumpcap has the interface open: from then on nothing is missed.
  const auto capturing_by = Clock::now() + 30s;
  while (read_file(dir / "tshark.log").find("Capturing on") == std::string::npos) {
    INFO("tshark:\n" << read_file(dir / "tshark.log"));
    REQUIRE(Clock::now() < capturing_by);
    REQUIRE_FALSE(capture.wait_until(Clock::now() + 50ms).has_value());
  }

  Process run("fais_run",
              ns.exec({FAIS_RUN_EXE, "--root", FAIS_SOURCE_DIR, "--map", fais_test::bundled_map("test").string(), "--agents", "1", "--team", "scripted", "--cycles",
                       std::to_string(kCycles), "--udp-only", "--runs", (dir / "runs").string(), "--domain", std::to_string(lease.domain())}),
              dir / "run.log");
  {
    const auto run_exit = run.wait_until(Clock::now() + 90s);
    INFO("fais run:\n" << read_file(dir / "run.log"));
    REQUIRE(run_exit.has_value());
    REQUIRE(run_exit->ok());
  }
  {
    capture.signal(SIGINT);
    const auto capture_exit = capture.wait_until(Clock::now() + 10s);
    INFO("tshark:\n" << read_file(dir / "tshark.log"));
    REQUIRE(capture_exit.has_value());
    REQUIRE(capture_exit->ok());
  }

  // Discovery: every writer announced with its topic and its type, and nothing but ours.
  std::map<std::string, std::set<std::string>> announced;  // topic -> types
  for (const std::string& line : fais_test::lines_of(read_capture(dir, {"-Y", kPublicationsWriter + " && rtps.param.topicName", "-T", "fields",
                                                                        "-e", "rtps.param.topicName", "-e", "rtps.param.typeName"}))) {
    const auto tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    const auto topics = split(line.substr(0, tab));
    const auto types = split(line.substr(tab + 1));
    REQUIRE(topics.size() == types.size());  // both are in every announcement
    for (std::size_t i = 0; i < topics.size(); ++i) announced[topics[i]].insert(types[i]);
  }
  const std::map<std::string, std::string> expected = {
      {"kernel/cycle", "fais::msg::KernelCycle"}, {"kernel/sense", "fais::msg::AgentSense"}, {"kernel/score", "fais::msg::Score"},
      {"kernel/sim_commands", "fais::msg::SimCommands"}, {"agent/connect", "fais::msg::AgentConnect"},
      {"agent/command", "fais::msg::AgentCommand"}, {"sim/update", "fais::msg::SimUpdate"}, {"gis/building", "fais::msg::Building"},
      {"gis/road", "fais::msg::Road"}, {"gis/world_part", "fais::msg::WorldPart"}, {"gis/status", "fais::msg::GisStatus"}};
  for (const auto& [topic, type] : expected) {
    INFO(topic);
    CHECK(announced[topic] == std::set<std::string>{type});
  }
  for (const auto& [topic, types] : announced) {
    INFO(topic);
    for (const auto& type : types) CHECK_THAT(type, Catch::StartsWith("fais::msg::"));
  }

  // User data: frames of DATA on those topics, named by the dissector from discovery.
  std::map<std::string, int> frames;  // topic -> frames holding its DATA
  for (const std::string& line : fais_test::lines_of(read_capture(dir, {"-Y", kUserData, "-T", "fields", "-e", "rtps.param.topicName"}))) {
    const auto topics = split(line);
    for (const std::string& topic : std::set<std::string>(topics.begin(), topics.end())) ++frames[topic];
  }
  for (const auto& [topic, type] : expected) {
    // The launcher's kernel/score reader is the only one, not waited for, and the topic is
    // volatile: in a run this short it may match the kernel's writer only after the last score.
    if (topic == "kernel/score") continue;
    // Served for tools only: processes read the map as gis/world_part, so no reader matches these.
    if (topic == "gis/building" || topic == "gis/road") continue;
    INFO(topic);
    CHECK(frames[topic] > 0);
  }
  // The kernel begins and ends every cycle, each reader its own datagram; the agent answers each sense.
  CHECK(frames["kernel/cycle"] >= kCycles);
  CHECK(frames["agent/command"] >= kCycles / 2);
  CHECK(frames["sim/update"] >= kCycles / 2);

  // The loopback profile, seen from the wire: every datagram from and to 127.0.0.1.
  CHECK(fais_test::lines_of(read_capture(dir, {"-Y", "!(ip.src == 127.0.0.1 && ip.dst == 127.0.0.1)"})).empty());
  CHECK_FALSE(fais_test::lines_of(read_capture(dir, {"-Y", "ip.src == 127.0.0.1 && rtps"})).empty());
}
