// fais::eval::read_suite: a benchmark file's maps and seed ranges, and its faults named by line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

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
