// Another DDS implementation reads a running FAIS system: Cyclone DDS readers (cyclone_reader,
// types from our IDL through Cyclone's idlc) take kernel/score and gis/map_info from a `fais run`
// on sakae, and what they read is what the run recorded.

#include <catch2/catch.hpp>


#include <chrono>
#include <set>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"
#include "fais/transport/participant.hpp"
#include "fais/transport/participant_qos.hpp"
#include "run_to_end.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;
using nlohmann::json;

constexpr int kCycles = 100;
/// kernel/score is volatile, and a run without agents starts cycling as soon as the kernel has
/// the map: Cyclone, which learns of the kernel only from its own announcements (every 100 ms),
/// matched the score writer after cycle 5 in 2 of 6 tries. It must read the scores from then on.
constexpr int kScoresRead = kCycles - 20;

/// Cyclone on loopback only, like every participant of ours: the lo interface, no multicast,
/// unicast discovery to 127.0.0.1 on the ports of participant indices 0..60 (our profile
/// announces itself to the same range, launch/qos/localhost.xml). It announces itself every
/// 100 ms rather than every 30 s: it starts before the system, whose participants must hear it
/// while the run lasts (without this it missed the 3-second run in 4 of 5 tries).
std::string cyclone_uri() {
  return "CYCLONEDDS_URI=<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><SPDPInterval>100ms</SPDPInterval><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

}  // namespace

TEST_CASE("Cyclone DDS reads kernel/score and gis/map_info of a running system", "[e2e][interop]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("cyclone");
  const std::string domain = std::to_string(lease.domain());
  // The readers first: kernel/score is VOLATILE, so they must have matched before the kernel writes.
  Process scores("cyclone_scores", {FAIS_CYCLONE_READER_EXE, domain, "score", std::to_string(kScoresRead), "60"}, dir / "scores.jsonl",
                 {cyclone_uri()});
  Process map("cyclone_map", {FAIS_CYCLONE_READER_EXE, domain, "map_info", "1", "60"}, dir / "map.jsonl", {cyclone_uri()});
  Process run("fais_run",
              {FAIS_RUN_EXE, "--root", FAIS_SOURCE_DIR, "--map", fais_test::bundled_map("sakae").string(), "--runs", (dir / "runs").string(),
               "--domain", domain, "--cycles", std::to_string(kCycles), "--agents", "0"},
              dir / "run.log");
  const auto run_exit = run.wait_until(std::chrono::steady_clock::now() + 120s);
  const auto map_exit = map.wait_until(std::chrono::steady_clock::now() + 10s);
  const auto scores_exit = scores.wait_until(std::chrono::steady_clock::now() + 10s);
  INFO("fais_run:\n" << read_file(dir / "run.log") << "\nCyclone, kernel/score:\n" << read_file(dir / "scores.jsonl")
                     << "\nCyclone, gis/map_info:\n" << read_file(dir / "map.jsonl"));
  REQUIRE(run_exit.has_value());
  REQUIRE(run_exit->ok());
  REQUIRE(map_exit.has_value());
  CHECK(map_exit->ok());
  REQUIRE(scores_exit.has_value());
  CHECK(scores_exit->ok());

  const auto map_lines = fais_test::lines_of(read_file(dir / "map.jsonl"));
  REQUIRE(map_lines.size() == 1);
  const json info = json::parse(map_lines[0]);
  CHECK(info["name"] == "sakae");
  CHECK(info["sender"] == "gis");

  // Every cycle's score as the kernel recorded it, decoded by the other implementation.
  std::filesystem::path folder;
  for (const auto& e : std::filesystem::directory_iterator(dir / "runs")) folder = e.path();
  const auto cycles = fais::kernel::RunRecord::read_cycles(folder / "run.sqlite");
  REQUIRE(cycles.size() == kCycles);
  const auto lines = fais_test::lines_of(read_file(dir / "scores.jsonl"));
  REQUIRE(lines.size() == kScoresRead);
  int previous = 0;
  for (const std::string& line : lines) {
    const json s = json::parse(line);
    INFO(line);
    const int cycle = s["cycle"].get<int>();
    // In order, none missing once it reads.
    if (previous > 0) REQUIRE(cycle == previous + 1);
    REQUIRE(cycle >= 1);
    REQUIRE(cycle <= kCycles);
    previous = cycle;
    const auto& row = cycles[static_cast<std::size_t>(cycle - 1)];
    CHECK(s["sender"] == "kernel");
    CHECK(s["building_damage_score"].get<double>() == Approx(row.building_damage_score).margin(1e-6));
    CHECK(s["buildings_on_fire"] == row.buildings_on_fire);
  }
}

namespace {

/// Whether a socket on this host binds UDP `port` (transport::udp_port_free's bind fails).
bool udp_port_bound(int port) { return !fais::transport::udp_port_free(static_cast<std::uint32_t>(port)); }

/// The discovery port of participant `id` on `domain` (RTPS 9.6.1.1 with the default port numbers).
int discovery_port(int domain, int id) { return 7400 + 250 * domain + 10 + 2 * id; }

/// Each cycle's building damage score of a run folder's record.
std::vector<double> scores_of(const std::filesystem::path& folder) {
  std::vector<double> out;
  for (const auto& row : fais::kernel::RunRecord::read_cycles(folder / "run.sqlite")) out.push_back(row.building_damage_score);
  return out;
}

/// The agents the kernel let join, from the record's events.
std::set<fais::EntityId> joined(const std::filesystem::path& folder) {
  std::set<fais::EntityId> out;
  for (const auto& e : fais::kernel::RunRecord::read_events(folder / "run.sqlite")) {
    if (e.row.kind == "join") out.insert(e.row.subject);
  }
  return out;
}

}  // namespace

TEST_CASE("agents join with a Cyclone DDS participant and a Fast DDS spy on the domain, and the run is the run without them",
          "[e2e][interop]") {
  // Issue 24: a participant of another program started first takes the domain's lowest free
  // participant id. With fixed seats the gis and the kernel moved up, the agents announced to the
  // stranger and to the gis, never to the kernel, and every agent gave up. fais run now seats the
  // hubs on the ids free when it starts and hands the seats to every process.
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("cyclone_team");
  const int domain = lease.domain();
  // Long enough that a stranger that missed the hubs' first announcements learns of them from
  // the next (every second, launch/qos/localhost.xml) and still reads kStrangerReads scores in
  // order: 60 cycles (1.4 s) left the Cyclone participant without the kernel's writer in about
  // one run of six.
  constexpr int kCycles = 200;
  constexpr int kStrangerReads = 50;
  const std::vector<std::string> args = {"--map", fais_test::bundled_map("sakae").string(), "--agents", "3", "--cycles",
                                         std::to_string(kCycles), "--seed", "2", "--domain", std::to_string(domain)};
  const auto clean = fais_test::fais_run_to_end(dir, "clean", args);

  // The strangers first, each holding its participant id for the whole run: Cyclone with four
  // readers (it takes id 0 of the domain), then the spy echoing kernel/score (a tool, from id 4).
  REQUIRE_FALSE(udp_port_bound(discovery_port(domain, 0)));
  Process cyclone("cyclone_several", {FAIS_CYCLONE_READER_EXE, std::to_string(domain), "several", std::to_string(kStrangerReads), "120"},
                  dir / "cyclone.jsonl", {cyclone_uri()});
  Process spy("fais_spy", {FAIS_SPY_EXE, "echo", "kernel/score", "--domain", std::to_string(domain), "--count", std::to_string(kStrangerReads),
                           "--wait", "120"},
              dir / "spy.jsonl");
  const auto seated = std::chrono::steady_clock::now() + 20s;
  while (!(udp_port_bound(discovery_port(domain, 0)) && udp_port_bound(discovery_port(domain, fais::transport::kFirstToolId))) &&
         std::chrono::steady_clock::now() < seated) {
    // Waits on the strangers' exit (each must stay for the whole run) for 20 ms between looks.
    REQUIRE_FALSE(cyclone.wait_until(std::chrono::steady_clock::now() + 20ms).has_value());
    REQUIRE_FALSE(spy.poll().has_value());
  }
  REQUIRE(udp_port_bound(discovery_port(domain, 0)));
  REQUIRE(udp_port_bound(discovery_port(domain, fais::transport::kFirstToolId)));

  const auto crowded = fais_test::fais_run_to_end(dir, "crowded", args);
  const auto cyclone_exit = cyclone.wait_until(std::chrono::steady_clock::now() + 20s);
  const auto spy_exit = spy.wait_until(std::chrono::steady_clock::now() + 20s);
  // One that did not finish is stopped now, so that it prints its counts (samples, writers
  // matched) for the message below.
  if (!cyclone_exit) cyclone.stop();
  INFO("run:\n" << read_file(dir / "crowded.log") << "\nCyclone:\n" << read_file(dir / "cyclone.jsonl") << "\nspy:\n"
                << read_file(dir / "spy.jsonl"));

  // The hubs sat above the strangers, and said so.
  const json run = json::parse(read_file(crowded / "run.json"));
  const std::string seats = run["options"]["seats"].get<std::string>();
  CHECK(seats.find("gis=0") == std::string::npos);
  CHECK(read_file(dir / "crowded.log").find("hub seats " + seats) != std::string::npos);

  // Every agent joined (three brigades and the station), as in the clean run, and the run is the same.
  CHECK(joined(crowded).size() == 4);
  CHECK(joined(crowded) == joined(clean));
  CHECK(run["status"] == "complete");
  CHECK(run["score"]["building_damage_score"] ==
        json::parse(read_file(clean / "run.json"))["score"]["building_damage_score"]);
  const std::vector<double> expected = scores_of(clean);
  REQUIRE(expected.size() == kCycles);
  CHECK(scores_of(crowded) == expected);

  // Both strangers read the scores while the run went on, Cyclone's reliable reader in order.
  REQUIRE(cyclone_exit.has_value());
  CHECK(cyclone_exit->ok());
  REQUIRE(spy_exit.has_value());
  CHECK(spy_exit->ok());
  int cyclone_scores = 0;
  int previous = 0;
  for (const std::string& line : fais_test::lines_of(read_file(dir / "cyclone.jsonl"))) {
    const json s = json::parse(line);
    if (s.contains("samples")) {
      if (s["reader"] == "building_transient_local") CHECK(s["samples"].get<int>() > 0);
      continue;
    }
    const int cycle = s["cycle"].get<int>();
    INFO(line);
    if (previous > 0) REQUIRE(cycle == previous + 1);
    REQUIRE(cycle >= 1);
    REQUIRE(cycle <= kCycles);
    CHECK(s["building_damage_score"].get<double>() == Approx(expected[static_cast<std::size_t>(cycle - 1)]).margin(1e-6));
    previous = cycle;
    ++cyclone_scores;
  }
  CHECK(cyclone_scores == kStrangerReads);
  CHECK(fais_test::lines_of(read_file(dir / "spy.jsonl")).size() >= static_cast<std::size_t>(kStrangerReads));
}
