// The fais_map executable (FAIS_MAP_EXE) run as a child process on the test map and on broken
// copies of it: exit codes, the summary's figures, one error line on stderr. And summarise /
// format_summary in process on every bundled map.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "../common/temp_dir.hpp"
#include "bundled_maps.hpp"
#include "fais_map_run.hpp"
#include "fais/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais_test::kBundledMaps;


/// The value after a summary label ("  buildings      37" -> "37"), or "" when no line has it.
std::string summary_value(const std::string& out, const std::string& label) {
  for (const std::string& line : fais_test::lines_of(out)) {
    const std::string lead = "  " + label + " ";
    if (line.rfind(lead, 0) != 0) continue;
    return line.substr(line.find_first_not_of(' ', lead.size()));
  }
  return {};
}

TEST_CASE("fais_map on the test map exits 0 and prints its figures", "[unit][gis][fais_map]") {
  const fais_test::BundledMapFacts& kTest = kBundledMaps[0];
  const std::size_t kPassable = fais_test::scanned_gml("test").passable_sides();
  const std::size_t kAreas = kTest.buildings + kTest.roads;

  const fais_test::FaisMapRun sut = fais_test::run_fais_map({fais_test::map_dir("test").string()});

  INFO("stdout:\n" << sut.out << "stderr:\n" << sut.err);
  REQUIRE(sut.exit_code == fais::kExitOk);
  REQUIRE(sut.err.empty());
  REQUIRE(summary_value(sut.out, "buildings") == std::to_string(kTest.buildings));
  REQUIRE(summary_value(sut.out, "roads") == std::to_string(kTest.roads));
  REQUIRE(summary_value(sut.out, "nodes") == std::to_string(kTest.nodes));
  REQUIRE(summary_value(sut.out, "edges") ==
          std::to_string(kTest.edges) + " (" + std::to_string(kPassable) + " passable area sides)");
  REQUIRE(summary_value(sut.out, "refuges") == std::to_string(kTest.refuges));
  REQUIRE(summary_value(sut.out, "hydrants") == std::to_string(kTest.hydrants));
  REQUIRE(summary_value(sut.out, "gas stations") == std::to_string(kTest.gas_stations));
  REQUIRE(summary_value(sut.out, "fires") == std::to_string(kTest.fires));
  REQUIRE(summary_value(sut.out, "fire brigades") == std::to_string(kTest.brigades));
  REQUIRE(summary_value(sut.out, "fire stations") == "1 (added by FAIS)");
  REQUIRE(summary_value(sut.out, "road graph") == std::to_string(kAreas) + " areas in 1 connected component(s)");
  REQUIRE_THAT(sut.out, Contains("map test (random.seed " + std::to_string(kTest.seed) + ")"));
}

TEST_CASE("fais_map on a broken map exits 2 with one stderr line naming the file and line",
          "[unit][gis][fais_map]") {
  const fais_test::TempDir dir("fais_map_broken");
  fs::copy(fais_test::map_dir("test"), dir.path(), fs::copy_options::recursive);
  const fs::path gml = dir / "map/map.gml";
  // Edge 772's first directedNode (the line after its opening tag) now names no node.
  const std::string kEdge = "<gml:Edge gml:id=\"772\">\n      <gml:directedNode orientation=\"-\" xlink:href=";
  const int line = fais_test::replace_in_file(gml, kEdge + "\"#419\"/>", kEdge + "\"#999999\"/>") + 1;
  const std::string kWhere = gml.string() + ":" + std::to_string(line) + ": ";

  const fais_test::FaisMapRun sut = fais_test::run_fais_map({dir.path().string()});

  INFO("stdout:\n" << sut.out << "stderr:\n" << sut.err);
  REQUIRE(sut.exit_code == fais::kExitBadInput);
  const auto err = fais_test::lines_of(sut.err);
  REQUIRE(err.size() == 1);
  REQUIRE_THAT(err[0], StartsWith("error: " + kWhere) && Contains("unknown node 999999"));
  REQUIRE(summary_value(sut.out, "buildings").empty());
}

TEST_CASE("fais_map on a map with a bad config value exits 2 naming the cfg line", "[unit][gis][fais_map]") {
  const fais_test::TempDir dir("fais_map_bad_cfg");
  fs::copy(fais_test::map_dir("test"), dir.path(), fs::copy_options::recursive);
  const fs::path common = dir / "config/common.cfg";
  const int line = fais_test::replace_in_file(common, "random.seed: 1023", "random.seed: soon");

  const fais_test::FaisMapRun sut = fais_test::run_fais_map({dir.path().string()});

  INFO("stderr:\n" << sut.err);
  REQUIRE(sut.exit_code == fais::kExitBadInput);
  const auto err = fais_test::lines_of(sut.err);
  REQUIRE(err.size() == 1);
  REQUIRE_THAT(err[0], StartsWith("error: " + common.string() + ":" + std::to_string(line) + ": ") &&
                           Contains("random.seed"));
}

TEST_CASE("fais_map on a missing folder or without one exits 2", "[unit][gis][fais_map]") {
  const fais_test::TempDir dir("fais_map_missing");
  const std::string absent = (dir / "nowhere").string();

  const fais_test::FaisMapRun missing = fais_test::run_fais_map({absent});
  const fais_test::FaisMapRun no_args = fais_test::run_fais_map({});

  REQUIRE(missing.exit_code == fais::kExitBadInput);
  REQUIRE(fais_test::lines_of(missing.err).size() == 1);
  REQUIRE_THAT(missing.err, StartsWith("error: " + absent + ": "));
  REQUIRE(no_args.exit_code == fais::kExitBadInput);
  REQUIRE_THAT(no_args.err, StartsWith("usage: "));
}

TEST_CASE("summarise counts every bundled map", "[unit][gis][fais_map]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais::World& world = fais_test::bundled_world(m.name);
    const fais_test::ScannedGml& scan = fais_test::scanned_gml(m.name);
    double ground = 0, floor = 0;
    for (const fais::Building& b : world.map.buildings) {
      ground += b.ground_area_m2;
      floor += b.ground_area_m2 * b.floors;
    }

    const fais::gis::Summary sut = fais::gis::summarise(world);

    REQUIRE(sut.buildings == m.buildings);
    REQUIRE(sut.roads == m.roads);
    REQUIRE(sut.nodes == m.nodes);
    REQUIRE(sut.edges == m.edges);
    REQUIRE(sut.refuges == m.refuges);
    REQUIRE(sut.hydrants == m.hydrants);
    REQUIRE(sut.gas_stations == m.gas_stations);
    REQUIRE(sut.fires == m.fires);
    REQUIRE(sut.brigades == m.brigades);
    REQUIRE(sut.stations == 1);
    REQUIRE(sut.passable_edges == scan.passable_sides());
    REQUIRE(sut.graph_components == 1);
    REQUIRE(sut.width_m == Approx(scan.max_x - scan.min_x).margin(5e-4));
    REQUIRE(sut.height_m == Approx(scan.max_y - scan.min_y).margin(5e-4));
    REQUIRE(sut.ground_area_m2 == ground);
    REQUIRE(sut.floor_area_m2 == floor);
    REQUIRE(sut.floor_area_m2 > sut.ground_area_m2);  // some buildings drew 2 or 3 floors
  }
}

TEST_CASE("format_summary prints summarise's figures", "[unit][gis][fais_map]") {
  const fais::World& world = fais_test::bundled_world("sakae");
  const fais::gis::Summary summary = fais::gis::summarise(world);

  const std::string sut = fais::gis::format_summary(world, summary);

  REQUIRE(summary_value(sut, "buildings") == std::to_string(summary.buildings));
  REQUIRE(summary_value(sut, "hydrants") == std::to_string(summary.hydrants));
  REQUIRE(summary_value(sut, "fire brigades") == std::to_string(summary.brigades));
  REQUIRE(summary_value(sut, "ground area") == std::to_string(std::lround(summary.ground_area_m2)) + " m2");
  std::ostringstream extent;
  extent << std::fixed << std::setprecision(1) << summary.width_m << " m x " << summary.height_m << " m";
  REQUIRE(summary_value(sut, "extent") == extent.str());
}

}  // namespace
