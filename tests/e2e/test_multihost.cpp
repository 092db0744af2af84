// A run across three hosts plays the run of one host: `fais run --remote firesim --remote agents`
// (gis and kernel) on h1, `fais node firesim` on h2 and `fais node agents` on h3, with the LAN
// profile, each host a network namespace of the test's own on a private bridge (netns.hpp).
// Discovery is by multicast (launch/qos/lan.xml) in one case and through a Fast DDS discovery
// server on h1 in the other. Each is compared with the same seed's run on one host (the root
// namespace, the loopback profile): cycle for cycle the same fire, the same commands, the same
// score.
//
// The brigades stand at the entrances of sakae's scenario fires, so they spray from the first
// cycles and the score depends on every extinguish command reaching the kernel in its cycle.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>

#include "fais/gis/map_loader.hpp"
#include "kernel_run.hpp"
#include "run_compare.hpp"
#include "netns.hpp"

namespace {

using namespace std::chrono_literals;
using fais::EntityId;
using fais::launch::Process;
using fais_test::Clock;
using fais_test::read_file;
using fais_test::Record;
using nlohmann::json;

constexpr int kCycles = 40;
constexpr int kAgents = 4;
constexpr auto kRunTimeout = 90s;
const std::string kSeed = "7";

/// The run's options, given alike to fais run and to every fais node: that is the whole contract.
std::vector<std::string> run_flags(const fais_test::ScratchDir& dir, int domain) {
  return {"--root", FAIS_SOURCE_DIR, "--map", fais_test::sakae().string(), "--scenario", (dir / "scenario.xml").string(), "--seed", kSeed,
          "--agents", std::to_string(kAgents), "--team", "scripted", "--cycles", std::to_string(kCycles), "--domain", std::to_string(domain)};
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The one folder fais run or fais node left in `runs`; empty while there is none yet.
std::filesystem::path only_folder(const std::filesystem::path& runs) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(runs, ec)) found.push_back(e.path());
  REQUIRE(found.size() <= 1);
  return found.empty() ? std::filesystem::path() : found[0];
}


/// A finished run's folder and record.
struct Finished {
  std::filesystem::path folder;
  json record;  ///< run.json (h1, one host) or node.json (h2, h3)
  std::string output;
};

/// The same seed on one host: fais run in the root namespace, loopback profile.
Finished one_host_run(const fais_test::ScratchDir& dir, int domain) {
  Process run("fais_run", joined({FAIS_RUN_EXE}, joined(run_flags(dir, domain), {"--runs", (dir / "one").string()})), dir / "one.log");
  const auto exit = run.wait_until(Clock::now() + kRunTimeout);
  Finished out{only_folder(dir / "one"), {}, read_file(dir / "one.log")};
  INFO("one-host run:\n" << out.output);
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  out.record = json::parse(read_file(out.folder / "run.json"));
  REQUIRE(out.record["status"] == "complete");
  REQUIRE(out.record["score"]["cycles"] == kCycles);
  REQUIRE(fais_test::sprays_in(out.folder) > 0);  // the brigades' extinguishing is part of the score
  return out;
}

/// The three hosts' processes: fais run (gis, kernel) on h1, fais node firesim on h2, fais node
/// agents on h3, all with the LAN profile and `extra` flags.
class ThreeHosts {
public:
  ThreeHosts(const fais_test::VirtualLan& lan, const fais_test::ScratchDir& dir, int domain, const std::vector<std::string>& extra)
      : dir_(dir),
        flags_(joined(joined(run_flags(dir, domain), {"--qos", (std::filesystem::path(FAIS_SOURCE_DIR) / "launch/qos/lan.xml").string()}), extra)),
        h1_("h1", lan.host(1).exec(joined({FAIS_RUN_EXE}, joined(flags_, {"--runs", (dir / "h1").string(), "--remote", "firesim", "--remote", "agents"}))),
            dir / "h1.log"),
        h2_("h2", lan.host(2).exec(joined({FAIS_NODE_EXE}, joined(flags_, {"--runs", (dir / "h2").string(), "firesim"}))), dir / "h2.log"),
        h3_("h3", lan.host(3).exec(joined({FAIS_NODE_EXE}, joined(flags_, {"--runs", (dir / "h3").string(), "agents"}))), dir / "h3.log") {}

  Process& h1() { return h1_; }
  std::string output(const std::string& host) const { return read_file(dir_ / (host + ".log")); }
  std::string outputs() const {
    std::string out;
    for (const char* h : {"h1", "h2", "h3"}) out += std::string(h) + ":\n" + fais_test::tail_of(dir_ / (std::string(h) + ".log"), 25);
    return out;
  }

  /// Waits for all three to end; requires each to end with exit code 0. Returns the folders.
  std::array<Finished, 3> finish() {
    const auto deadline = Clock::now() + kRunTimeout;
    std::array<Finished, 3> out;
    int i = 0;
    for (Process* p : {&h1_, &h2_, &h3_}) {
      const auto exit = p->wait_until(deadline);
      INFO(p->name() << " did not end well; outputs:\n" << outputs());
      REQUIRE(exit.has_value());
      REQUIRE(exit->ok());
      Finished& f = out[static_cast<std::size_t>(i++)];
      f.folder = only_folder(dir_ / p->name());
      REQUIRE_FALSE(f.folder.empty());
      f.record = json::parse(read_file(f.folder / (p->name() == "h1" ? "run.json" : "node.json")));
      f.output = output(p->name());
    }
    return out;
  }

private:
  const fais_test::ScratchDir& dir_;
  std::vector<std::string> flags_;
  Process h1_;
  Process h2_;
  Process h3_;
};

std::vector<std::string> names_of(const json& processes) {
  std::vector<std::string> out;
  for (const auto& p : processes) out.push_back(p["name"]);
  return out;
}

/// The three-host run against the one-host run, and every process where it should be.
void check_three_hosts(const fais_test::VirtualLan& lan, const std::vector<EntityId>& brigades, const Finished& one,
                       const std::array<Finished, 3>& hosts) {
  const auto& [h1, h2, h3] = hosts;
  INFO("h1:\n" << h1.output << "h2:\n" << h2.output << "h3:\n" << h3.output);

  // h1 ran the gis and the kernel only; the run finished whole.
  REQUIRE(h1.record["status"] == "complete");
  CHECK(names_of(h1.record["processes"]) == std::vector<std::string>{"gis", "kernel"});
  REQUIRE(h1.record["score"]["cycles"] == kCycles);

  // h2 ran the fire simulator, h3 the brigades, each in its own namespace, and all ended well.
  std::vector<std::string> agent_names;
  for (EntityId id : brigades) agent_names.push_back("agent_" + std::to_string(id));
  CHECK(names_of(h2.record["processes"]) == std::vector<std::string>{"firesim"});
  CHECK(names_of(h3.record["processes"]) == agent_names);
  for (const Finished* node : {&h2, &h3}) {
    CHECK(node->record["status"] == "complete");
    CHECK(node->record["exit_code"] == 0);
    for (const auto& p : node->record["processes"]) {
      INFO(p.dump());
      CHECK(p["exit"] == "exit code 0");
    }
  }
  CHECK(h2.record["host"]["net_namespace"] == lan.host(2).net_id());
  CHECK(h3.record["host"]["net_namespace"] == lan.host(3).net_id());
  CHECK(fais_test::sprays_in(h3.folder) > 0);

  // The kernel on h1 took every brigade and the simulator in: from the other namespaces, so over the bridge.
  const Record r = Record::read(h1.folder / "run.sqlite");
  std::vector<EntityId> joins;
  int simulator_joins = 0;
  for (const auto& e : r.events) {
    if (e.row.kind == "join") joins.push_back(e.row.subject);
    simulator_joins += e.row.kind == "simulator_join" && e.row.detail == "firesim";
  }
  std::sort(joins.begin(), joins.end());
  CHECK(joins == brigades);
  CHECK(simulator_joins == 1);

  // Cycle for cycle the one-host run's fire and commands, so its score.
  const Record w = Record::read(one.folder / "run.sqlite");
  fais_test::check_same_fire_each_cycle(w, r);
  CHECK(fais_test::commands_of(w) == fais_test::commands_of(r));
  CHECK(h1.record["score"]["building_damage_score"] == one.record["score"]["building_damage_score"]);
  CHECK(h1.record["score"]["burnt_ratio"] == one.record["score"]["burnt_ratio"]);
}

}  // namespace

TEST_CASE("three hosts with multicast discovery play the one-host run: same fire, same commands, same score",
          "[e2e][multihost][multicast]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("multihost_multicast");
  const auto brigades = fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const Finished one = one_host_run(dir, lease.domain());

  const fais_test::VirtualLan lan(lease.domain(), 3);  // before the processes: deleted after they end
  ThreeHosts hosts(lan, dir, lease.domain(), {});
  check_three_hosts(lan, brigades, one, hosts.finish());
}

TEST_CASE("three hosts discovering through a discovery server on h1 play the one-host run, and find nothing without it",
          "[e2e][multihost][discovery-server]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("multihost_server");
  const auto brigades = fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const Finished one = one_host_run(dir, lease.domain());

  const fais_test::VirtualLan lan(lease.domain(), 3);
  const std::string server = lan.address(1) + ":11811";
  ThreeHosts hosts(lan, dir, lease.domain(), {"--discovery-server", server});

  // Control: with the server not yet running, the launcher on h1 cannot find the gis beside it,
  // though the gis is serving; so what follows is discovery through the server, not multicast.
  const auto deadline = Clock::now() + 30s;
  auto gis_serving = [&] {
    const auto folder = only_folder(dir / "h1");
    return !folder.empty() && read_file(folder / "gis.log").find("serving map") != std::string::npos;
  };
  while (!gis_serving()) {
    INFO("waiting for the gis on h1 to serve; outputs:\n" << hosts.outputs());
    REQUIRE(Clock::now() < deadline);
    REQUIRE_FALSE(hosts.h1().wait_until(Clock::now() + 50ms).has_value());
  }
  // A launcher that discovers the gis has the map within milliseconds of its serving.
  REQUIRE_FALSE(hosts.h1().wait_until(Clock::now() + 1500ms).has_value());
  // fais run starts the kernel once it has the map.
  CHECK(names_of(json::parse(read_file(only_folder(dir / "h1") / "run.json"))["processes"]) == std::vector<std::string>{"gis"});

  Process discovery("fast-discovery-server",
                    lan.host(1).exec({fais_test::find_program("fast-discovery-server").string(), "-i", "0", "-l", lan.address(1), "-p", "11811"}),
                    dir / "server.log");
  check_three_hosts(lan, brigades, one, hosts.finish());
  CHECK(read_file(dir / "server.log").find("Server is running") != std::string::npos);
}
