// fais::eval::read_suite: a benchmark file's maps and seed ranges, and its faults named by line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/eval/scheduler.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

fs::path write_suite(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("fais-suite-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "maps" / "a");
  fs::create_directories(dir / "maps" / "b");
  std::ofstream(dir / "s.cfg") << text;
  return dir;
}

std::string error_of(const fs::path& dir) {
  try {
    fais::eval::read_suite((dir / "s.cfg").string(), dir);
  } catch (const fais::InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

}  // namespace

TEST_CASE("A suite names its maps and two seed ranges that share no seed", "[unit][eval][suite]") {
  const fs::path dir = write_suite("good", "suite.description: two maps\nsuite.maps: maps/a maps/b\n"
                                           "suite.tuning-seeds: 101-103\nsuite.report-seeds: 1-10\n");
  const fais::eval::Suite sut = fais::eval::read_suite((dir / "s.cfg").string(), dir);
  CHECK(sut.description == "two maps");
  CHECK(sut.maps == std::vector<std::string>{"maps/a", "maps/b"});
  CHECK(sut.tuning_seeds == "101-103");
  CHECK(sut.report_seeds == "1-10");
  fs::remove_all(dir);
}

TEST_CASE("A suite's faults are named with the file and line", "[unit][eval][suite]") {
  const fs::path overlap = write_suite("overlap", "suite.maps: maps/a\nsuite.tuning-seeds: 5-12\nsuite.report-seeds: 1-10\n");
  CHECK_THAT(error_of(overlap), Contains("s.cfg:3: seed 5 is both a tuning and a report seed"));
  const fs::path missing = write_suite("missing", "suite.maps: maps/a maps/rcr2019/X\nsuite.tuning-seeds: 1\nsuite.report-seeds: 2\n");
  CHECK_THAT(error_of(missing), Contains("s.cfg:1: suite.maps: maps/rcr2019/X is not a map folder") &&
                                    Contains("./fais unpack ../shared/maps/rcr2019/*.tar.gz"));
  const fs::path bad = write_suite("bad", "suite.maps: maps/a\nsuite.tuning-seeds: 1-x\nsuite.report-seeds: 2\n");
  CHECK_THAT(error_of(bad), Contains("s.cfg:2: suite.tuning-seeds:"));
  const fs::path none = write_suite("none", "suite.maps: maps/a\nsuite.tuning-seeds: 1\n");
  CHECK_THAT(error_of(none), Contains("suite.report-seeds: missing"));
  CHECK_THROWS_WITH(fais::eval::read_suite("no-such-suite", none), Contains("--suite no-such-suite: no such suite"));
  for (const fs::path& d : {overlap, missing, bad, none}) fs::remove_all(d);
}

TEST_CASE("A suite's made cases: a map, a scenario recipe and settings over the map's config", "[unit][eval][suite]") {
  const fs::path dir = write_suite("cases", "suite.maps: maps/a\nsuite.tuning-seeds: 1\nsuite.report-seeds: 2\n"
                                            "suite.cases: spread\n"
                                            "suite.case.spread.map: maps/b\n"
                                            "suite.case.spread.scenario: fires=12 brigades=24 cluster=150.5 station=no\n"
                                            "suite.case.spread.config: comms/none.cfg ignition.random.lambda=0.01\n");
  fs::create_directories(dir / "maps" / "b" / "config" / "comms");
  fs::create_directories(dir / "maps" / "b" / "map");
  std::ofstream(dir / "maps" / "b" / "config" / "comms" / "none.cfg") << "comms.channels.count: 1\n";
  std::ofstream(dir / "maps" / "b" / "config" / "kernel.cfg") << "kernel.timesteps: 100\nignition.random.lambda: 0.05\n";
  const fais::eval::Suite sut = fais::eval::read_suite((dir / "s.cfg").string(), dir);
  REQUIRE(sut.cases.size() == 1);
  const fais::eval::SuiteCase& c = sut.cases[0];
  CHECK(c.name == "spread");
  CHECK(c.map == "maps/b");
  CHECK(c.scenario.fires == 12);
  CHECK(c.scenario.brigades == 24);
  CHECK(c.scenario.fire_cluster_m == Approx(150.5));
  CHECK_FALSE(c.scenario.fire_station);
  CHECK(c.scenario.refuges == -1);  // not given: the map's own count
  CHECK(c.config == std::vector<std::string>{"comms/none.cfg", "ignition.random.lambda=0.01"});
  // Its folder: the map's config with the case's settings last (they win).
  const fs::path folder = dir / "out" / "spread";
  fais::eval::write_case_folder(c, dir, folder);
  CHECK(fs::is_symlink(folder / "map"));
  const fais::Config config = fais::Config::load(folder / "config" / "kernel.cfg");
  CHECK(config.get_double("ignition.random.lambda", 0) == Approx(0.01));
  CHECK(config.get_int("comms.channels.count", 0) == 1);
  CHECK(config.get_int("kernel.timesteps", 0) == 100);
  // The source map's config is untouched.
  CHECK(fais::Config::load(dir / "maps" / "b" / "config" / "kernel.cfg").get_double("ignition.random.lambda", 0) == Approx(0.05));
  fs::remove_all(dir);
}

TEST_CASE("A suite case's faults are named with the file and line", "[unit][eval][suite]") {
  const std::string head = "suite.maps: maps/a\nsuite.tuning-seeds: 1\nsuite.report-seeds: 2\nsuite.cases: c\n";
  const fs::path nomap = write_suite("nomap", head);
  CHECK_THAT(error_of(nomap), Contains("s.cfg:4: suite.cases: case 'c' has no suite.case.c.map"));
  const fs::path badkey = write_suite("badkey", head + "suite.case.c.map: maps/b\nsuite.case.c.scenario: fires=3 flames=2\n");
  CHECK_THAT(error_of(badkey), Contains("s.cfg:6: suite.case.c.scenario: 'flames=2': no such key"));
  const fs::path badnum = write_suite("badnum", head + "suite.case.c.map: maps/b\nsuite.case.c.scenario: fires=many\n");
  CHECK_THAT(error_of(badnum), Contains("'fires=many': expected KEY=NUMBER"));
  const fs::path nofile = write_suite("nofile", head + "suite.case.c.map: maps/b\nsuite.case.c.config: comms/x.cfg\n");
  CHECK_THAT(error_of(nofile), Contains("s.cfg:6: suite.case.c.config:") && Contains("comms/x.cfg does not exist"));
  for (const fs::path& d : {nomap, badkey, badnum, nofile}) fs::remove_all(d);
}
