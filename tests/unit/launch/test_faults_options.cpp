// The fault options of `fais run` (launch/faults.hpp) and the run context (roles.hpp): what each
// spec means, and a one-line error naming the option and the fault for every bad one.

#include <catch2/catch.hpp>

#include <sstream>

#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/launch/faults.hpp"
#include "fais/launch/roles.hpp"

namespace {

using fais::InputError;
using Catch::Matchers::Contains;

std::filesystem::path map(const char* name) { return std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / name; }

/// The cfg text as a Config merged over nothing, to read back what --noise wrote.
std::string value(const std::string& cfg, const std::string& key) {
  std::istringstream in(cfg);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ": ", 0) == 0) return line.substr(key.size() + 2);
  }
  return "(missing)";
}

}  // namespace

TEST_CASE("option --noise F/D sets input failure and dropout on every channel and output noise off", "[launch][faults]") {
  const fais::Config config = fais::gis::load_map_config(map("sakae"));  // 2 channels (comms-03-midle.cfg)
  const std::string cfg = fais::launch::noise_config({"0.2/0.1"}, config);
  for (const char* ch : {"0", "1"}) {
    const std::string base = std::string("comms.channels.") + ch + ".noise.";
    CHECK(value(cfg, base + "input.failure.use") == "yes");
    CHECK(value(cfg, base + "input.failure.p") == "0.2");
    CHECK(value(cfg, base + "input.dropout.use") == "yes");
    CHECK(value(cfg, base + "input.dropout.p") == "0.1");
    CHECK(value(cfg, base + "output.dropout.use") == "no");
    CHECK(value(cfg, base + "output.failure.use") == "no");
  }
  CHECK(value(cfg, "comms.channels.2.noise.input.failure.use") == "(missing)");
}

TEST_CASE("option --noise CH=F/D names one channel, later specs win, and 0 switches a stage off", "[launch][faults]") {
  const fais::Config config = fais::gis::load_map_config(map("sakae"));
  const std::string cfg = fais::launch::noise_config({"0.3/0.3", "1=0/0.5"}, config);
  CHECK(value(cfg, "comms.channels.0.noise.input.failure.p") == "0.3");
  CHECK(value(cfg, "comms.channels.1.noise.input.failure.use") == "no");
  CHECK(value(cfg, "comms.channels.1.noise.input.dropout.p") == "0.5");
}

TEST_CASE("bad --noise specs name the spec and the fault", "[launch][faults]") {
  const fais::Config config = fais::gis::load_map_config(map("sakae"));
  CHECK_THROWS_WITH(fais::launch::noise_config({"1.5/0"}, config), Contains("--noise '1.5/0'") && Contains("not a probability"));
  CHECK_THROWS_WITH(fais::launch::noise_config({"0.2"}, config), Contains("expected FAILURE/DROPOUT"));
  CHECK_THROWS_WITH(fais::launch::noise_config({"7=0.1/0.1"}, config), Contains("channels 0..1"));
  CHECK_THROWS_AS(fais::launch::noise_config({"x=0.1/0.1"}, config), InputError);
}

TEST_CASE("option --drop takes [GROUP=]PERCENT for the four groups", "[launch][faults]") {
  const auto drops = fais::launch::parse_drops({"20", "firesim=10", "kernel=0"});
  CHECK(drops.at("agents") == 20);
  CHECK(drops.at("firesim") == 10);
  CHECK(drops.at("kernel") == 0);
  CHECK_FALSE(drops.contains("gis"));
  CHECK_THROWS_WITH(fais::launch::parse_drops({"station=5"}), Contains("'station' is not gis, kernel, firesim or agents"));
  CHECK_THROWS_WITH(fais::launch::parse_drops({"agents=101"}), Contains("over 100 percent"));
  CHECK_THROWS_WITH(fais::launch::parse_drops({"agents=-1"}), Contains("not a whole number"));
}

TEST_CASE("option --kill PROCESS@CYCLE[:after-update][+DELAY]", "[launch][faults]") {
  const auto k = fais::launch::parse_kill("firesim@20");
  CHECK(k.process == "firesim");
  CHECK(k.cycle == 20);
  CHECK(k.delay == std::chrono::milliseconds(2000));
  CHECK_FALSE(k.after_update);
  CHECK(fais::launch::parse_kill("agent_204590@10+500ms").delay == std::chrono::milliseconds(500));
  CHECK(fais::launch::parse_kill("agent_204590@10+3s").delay == std::chrono::milliseconds(3000));
  const auto crash = fais::launch::parse_kill("firesim@8:after-update+1s");
  CHECK(crash.after_update);
  CHECK(crash.cycle == 8);
  CHECK(crash.delay == std::chrono::milliseconds(1000));
  CHECK_THROWS_WITH(fais::launch::parse_kill("kernel@5"), Contains("only firesim and agent_<id>"));
  CHECK_THROWS_WITH(fais::launch::parse_kill("agent_1@5:after-update"), Contains("only firesim has an after-update"));
  CHECK_THROWS_WITH(fais::launch::parse_kill("firesim"), Contains("expected PROCESS@CYCLE"));
  CHECK_THROWS_WITH(fais::launch::parse_kill("firesim@0"), Contains("cycles start at 1"));
  CHECK_THROWS_WITH(fais::launch::parse_kill("firesim@5+xs"), Contains("delay"));
}

TEST_CASE("the run context takes the run's settings, and every process's flags from it", "[launch][roles]") {
  const fais::World world = fais::gis::load_map_folder(map("sakae"));
  fais::launch::RunSettings settings;
  settings.map_dir = map("sakae");
  settings.seed = 7;
  settings.domain = 42;
  settings.agents = 2;
  settings.drops = {"agents=20"};
  settings.discovery_server = "10.250.1.1:11811";
  fais::launch::RunContext run = fais::launch::make_run_context(world, settings);
  run.dir = "/tmp/run";
  run.bin_dir = "/opt/fais/bin";
  CHECK(run.seed == 7);
  CHECK(run.domain == 42);
  CHECK(run.drop_data.at("agents") == 20);
  const auto brigades = fais::launch::first_brigades(world, 2);
  REQUIRE(brigades.size() == 2);

  const auto argv = fais::launch::process_argv(run, "agent_" + std::to_string(brigades[0]));
  auto has = [&](const std::vector<std::string>& a, const std::string& flag, const std::string& v) {
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
      if (a[i] == flag && a[i + 1] == v) return true;
    }
    return false;
  };
  CHECK(argv[0] == "/opt/fais/bin/brigade");  // the default team: fais
  CHECK(has(argv, "--strategy", "fais"));
  CHECK(has(argv, "--want", std::to_string(brigades[0])));
  CHECK(has(argv, "--domain", "42"));
  CHECK(has(argv, "--discovery-server", "10.250.1.1:11811"));
  CHECK(has(argv, "--drop-data", "20"));
  CHECK(has(argv, "--flow-limit", "12608/50"));  // 2 x (256 voice + 4000 radio + 2048) per think time / 20
  const auto firesim = fais::launch::process_argv(run, "firesim");
  CHECK(has(firesim, "--seed", "7"));
  CHECK(std::find(firesim.begin(), firesim.end(), "--drop-data") == firesim.end());  // only agents lose
  const auto restarted = fais::launch::process_argv(run, "firesim", true);
  CHECK(std::find(restarted.begin(), restarted.end(), "--resume") != restarted.end());
  CHECK(std::find(restarted.begin(), restarted.end(), "--udp-only") != restarted.end());

  settings.agents = 49;  // sakae has 48 fire brigades
  CHECK_THROWS_WITH(fais::launch::make_run_context(world, settings), Contains("only 48 fire brigades"));
  settings.agents = 0;
  settings.mode = "fast";
  CHECK_THROWS_WITH(fais::launch::make_run_context(world, settings), Contains("--mode"));
}

TEST_CASE("teams: fais runs its station beside its brigades unless --without station, b2 its own, b0 none", "[launch][roles]") {
  const fais::World world = fais::gis::load_map_folder(map("sakae"));
  fais::EntityId station = fais::kNoEntity;
  for (const auto& a : world.scenario.agents) {
    if (a.kind == fais::AgentKind::kFireStation) station = a.id;
  }
  REQUIRE(station != fais::kNoEntity);
  auto has = [](const std::vector<std::string>& a, const std::string& flag, const std::string& v = "") {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] == flag && (v.empty() || (i + 1 < a.size() && a[i + 1] == v))) return true;
    }
    return false;
  };
  fais::launch::RunSettings settings;
  settings.map_dir = map("sakae");
  settings.agents = 3;
  settings.station_config = "/opt/fais/station.cfg";
  auto context = [&] {
    auto run = fais::launch::make_run_context(world, settings);
    run.dir = "/tmp/run";
    run.bin_dir = "/opt/fais/bin";
    return run;
  };
  const auto brigade = "agent_" + std::to_string(fais::launch::first_brigades(world, 1)[0]);
  const auto station_process = "agent_" + std::to_string(station);

  auto run = context();
  CHECK(run.agents.size() == 4);  // 3 brigades and the station
  auto argv = fais::launch::process_argv(run, station_process);
  CHECK(argv[0] == "/opt/fais/bin/station");
  CHECK(has(argv, "--team", "fais"));
  CHECK(has(argv, "--config", "/opt/fais/station.cfg"));
  CHECK(has(fais::launch::process_argv(run, brigade), "--with-station"));
  CHECK(has(fais::launch::process_argv(run, brigade), "--station-config", "/opt/fais/station.cfg"));  // its own assignment's

  settings.without = {"station", "traffic"};
  run = context();
  CHECK(run.agents.size() == 3);
  argv = fais::launch::process_argv(run, brigade);
  CHECK_FALSE(has(argv, "--with-station"));
  CHECK(has(argv, "--without", "traffic"));  // its own assignment leaves traffic control out too

  settings.without = {};
  settings.team = "b2";
  run = context();
  CHECK(has(fais::launch::process_argv(run, station_process), "--team", "b2"));
  CHECK(has(fais::launch::process_argv(run, brigade), "--strategy", "b2"));

  settings.team = "b0";
  CHECK(context().agents.size() == 3);  // no coordination: no station
  settings.without = {"traffic"};
  CHECK_THROWS_WITH(context(), Contains("only team fais or fais-oracle has it"));
  settings.team = "fais";
  settings.without = {"prediction"};  // a module since issue 14
  CHECK(context().without.contains("prediction"));
  settings.without = {"radio"};
  CHECK_THROWS_WITH(context(), Contains("not a module that can be switched off"));
}

TEST_CASE("fais run's default plays every fire brigade of the scenario and the station as team fais, --agents 0 the fires alone",
          "[launch][roles]") {
  const fais::World world = fais::gis::load_map_folder(map("sakae"));
  const std::size_t brigades = world.scenario.count(fais::AgentKind::kFireBrigade);
  REQUIRE(brigades > 3);
  fais::launch::RunSettings settings;
  settings.map_dir = map("sakae");
  settings.station_config = "/opt/fais/station.cfg";
  auto run = fais::launch::make_run_context(world, settings);
  CHECK(run.team == "fais");
  CHECK(run.agents.size() == brigades + 1);  // and the station
  CHECK(fais::launch::first_brigades(world, fais::launch::kEveryBrigade).size() == brigades);
  run.dir = "/tmp/run";
  run.bin_dir = "/opt/fais/bin";
  CHECK(fais::launch::process_argv(run, "agent_" + std::to_string(run.agents.front()))[0] == "/opt/fais/bin/brigade");

  settings.team = "b0";  // --team T alone: every brigade, played by T
  CHECK(fais::launch::make_run_context(world, settings).agents.size() == brigades);
  settings.agents = 0;
  CHECK(fais::launch::make_run_context(world, settings).agents.empty());
  settings.team = "fais";
  CHECK(fais::launch::make_run_context(world, settings).agents.empty());
}
