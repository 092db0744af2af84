// Another DDS implementation reads a running FAIS system: Cyclone DDS readers (cyclone_reader,
// types from our IDL through Cyclone's idlc) take kernel/score and gis/map_info from a `fais run`
// on sakae, and what they read is what the run recorded.

#include <catch2/catch.hpp>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"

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
               "--domain", domain, "--cycles", std::to_string(kCycles)},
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
