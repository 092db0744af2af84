// fais::gis::read_gml on every bundled map: element counts, and every area's outline, area and
// centroid against the test's own scanner (gml_scan.hpp), which re-reads map.gml with string
// search and does its geometry in metres in double.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "bundled_maps.hpp"

namespace {

using fais_test::bundled_gml;
using fais_test::scanned_gml;

using fais_test::kBundledMaps;

// One millimetre: a centroid is truncated to the mm grid, as the server's (int) cast, so it may
// sit up to 1 mm below the exact one; the slack covers double vs long double arithmetic.
constexpr double kCentroidToleranceMm = 1.0 + 1e-6;

// The file's coordinates have three decimals, so in mm they are integers and twice an area is an
// integer number of mm^2: areas come in steps of 5e-7 m^2. Adding 1e-7 m^2 (well under a step,
// well over double rounding) before truncating gives the exact (int) of the exact area.
constexpr double kBelowAreaStepM2 = 1e-7;

TEST_CASE("read_gml counts buildings, roads, nodes and edges of every bundled map", "[unit][gis][gml]") {
  for (const fais_test::BundledMapFacts& expected : kBundledMaps) {
    INFO("map " << expected.name);

    const fais::Map& sut = bundled_gml(expected.name);

    REQUIRE(sut.buildings.size() == expected.buildings);
    REQUIRE(sut.roads.size() == expected.roads);
    REQUIRE(sut.gml_node_count == expected.nodes);
    REQUIRE(sut.gml_edge_count == expected.edges);
    REQUIRE(sut.name == expected.name);
  }
}

TEST_CASE("read_gml counts agree with an independent scan of every bundled map", "[unit][gis][gml]") {
  for (const fais_test::BundledMapFacts& expected : kBundledMaps) {
    INFO("map " << expected.name);
    const fais_test::ScannedGml& scan = scanned_gml(expected.name);

    const fais::Map& sut = bundled_gml(expected.name);

    REQUIRE(scan.nodes.size() == expected.nodes);
    REQUIRE(scan.edges.size() == expected.edges);
    REQUIRE(scan.building_count() == expected.buildings);
    REQUIRE(scan.areas.size() == expected.buildings + expected.roads);
    REQUIRE(sut.gml_node_count == scan.nodes.size());
    REQUIRE(sut.gml_edge_count == scan.edges.size());
  }
}

/// Checks every area of a map against the scanner: apexes in mm, neighbours, area, centroid.
void check_geometry(const std::string& name) {
  const fais_test::ScannedGml& scan = scanned_gml(name);
  const fais::Map& sut = bundled_gml(name);
  // Truncated to the mm, as the server's (int) casts (fais.gis.round-coordinates is off).
  auto mm = [](double m) { return static_cast<std::int32_t>(m * 1000.0); };

  REQUIRE(sut.extent == fais::Point{mm(scan.max_x - scan.min_x), mm(scan.max_y - scan.min_y)});
  std::size_t checked_buildings = 0;
  for (const fais_test::ScannedArea& expected : scan.areas) {
    INFO("map " << name << ", area " << expected.id);
    const fais::Area* area = sut.area(static_cast<fais::EntityId>(expected.id));
    REQUIRE(area != nullptr);
    REQUIRE((sut.building(area->id) != nullptr) == expected.building);

    const auto outline = fais_test::outline_m(scan, expected);
    REQUIRE(area->apexes.size() == outline.size());
    REQUIRE(area->edges.size() == outline.size());
    for (std::size_t i = 0; i < outline.size(); ++i) {
      const fais::Point p{mm(outline[i].first), mm(outline[i].second)};
      REQUIRE(area->apexes[i] == p);
      REQUIRE(area->edges[i].start == p);
      REQUIRE(area->edges[i].end == area->apexes[(i + 1) % outline.size()]);
      REQUIRE(area->edges[i].neighbour == expected.sides[i].neighbour);
    }

    const fais_test::AreaAndCentroid exact = fais_test::shoelace(outline);
    REQUIRE(area->area_m2 == Approx(exact.area_m2).epsilon(1e-9).margin(1e-6));
    REQUIRE(std::abs(area->centroid.x - exact.cx_m * 1000.0) <= kCentroidToleranceMm);
    REQUIRE(std::abs(area->centroid.y - exact.cy_m * 1000.0) <= kCentroidToleranceMm);
    if (const fais::Building* b = sut.building(area->id)) {
      REQUIRE(b->ground_area_m2 == static_cast<int>(exact.area_m2 + kBelowAreaStepM2));
      ++checked_buildings;
    }
  }
  REQUIRE(checked_buildings == sut.buildings.size());
}

TEST_CASE("read_gml outlines, areas and centroids of the test map match an independent computation",
          "[unit][gis][gml]") {
  check_geometry("test");
}

TEST_CASE("read_gml outlines, areas and centroids of sakae match an independent computation", "[unit][gis][gml]") {
  check_geometry("sakae");
}

TEST_CASE("read_gml outlines, areas and centroids of kobe match an independent computation", "[unit][gis][gml]") {
  check_geometry("kobe");
}

TEST_CASE("read_gml outlines, areas and centroids of paris match an independent computation", "[unit][gis][gml]") {
  check_geometry("paris");
}

/// The smallest x and the smallest y over every apex of every area.
fais::Point min_apex(const fais::Map& map) {
  fais::Point out{INT32_MAX, INT32_MAX};
  auto take = [&out](const fais::Area& a) {
    for (const fais::Point& p : a.apexes) out = {std::min(out.x, p.x), std::min(out.y, p.y)};
  };
  for (const fais::Building& b : map.buildings) take(b);
  for (const fais::Road& r : map.roads) take(r);
  return out;
}

TEST_CASE("read_gml puts the map's minimum node at the origin", "[unit][gis][gml]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    // Not every node is on an outline (sakae's westmost node is on none), so the smallest apex
    // sits where the scan's smallest outline node sits relative to the smallest node of all.
    const fais_test::ScannedGml& scan = scanned_gml(m.name);
    double outline_min_x = INFINITY, outline_min_y = INFINITY;
    for (const fais_test::ScannedArea& a : scan.areas) {
      for (const auto& [x, y] : fais_test::outline_m(scan, a)) {
        outline_min_x = std::min(outline_min_x, x);
        outline_min_y = std::min(outline_min_y, y);
      }
    }
    const fais::Point expected{static_cast<std::int32_t>(std::lround(outline_min_x * 1000.0)),
                               static_cast<std::int32_t>(std::lround(outline_min_y * 1000.0))};

    const fais::Point sut = min_apex(bundled_gml(m.name));

    REQUIRE(sut == expected);
  }
}

TEST_CASE("read_gml puts the test map's corner at exactly 0,0", "[unit][gis][gml]") {
  // Every node of the test map is on some outline.
  constexpr fais::Point kOrigin{0, 0};

  const fais::Point sut = min_apex(bundled_gml("test"));

  REQUIRE(sut == kOrigin);
}

TEST_CASE("read_gml keeps the file's floors, code and importance and sorts areas by id", "[unit][gis][gml]") {
  const fais_test::ScannedGml& scan = scanned_gml("test");
  long max_id = 0;
  for (const auto& [id, p] : scan.nodes) max_id = std::max(max_id, id);
  for (const auto& [id, e] : scan.edges) max_id = std::max(max_id, id);
  for (const auto& a : scan.areas) max_id = std::max(max_id, a.id);
  constexpr int kGmlFloors = 1;      // every building of the bundled files (rcrs-model.md 2.3)
  constexpr int kGmlImportance = 1;

  const fais::Map& sut = bundled_gml("test");

  REQUIRE(sut.max_id == max_id);
  REQUIRE(std::is_sorted(sut.buildings.begin(), sut.buildings.end(), [](auto& a, auto& b) { return a.id < b.id; }));
  REQUIRE(std::is_sorted(sut.roads.begin(), sut.roads.end(), [](auto& a, auto& b) { return a.id < b.id; }));
  for (const fais::Building& b : sut.buildings) {
    INFO("building " << b.id);
    REQUIRE(b.floors == kGmlFloors);
    REQUIRE(b.material == fais::Material::kWood);
    REQUIRE(b.importance == kGmlImportance);
    REQUIRE(b.use == fais::BuildingUse::kOrdinary);
    REQUIRE(b.total_area_m2() == b.ground_area_m2);
  }
  for (const fais::Road& r : sut.roads) REQUIRE_FALSE(r.hydrant);
}

TEST_CASE("read_gml reads a building's explicit floors and building code", "[unit][gis][gml]") {
  const fais_test::TempDir dir("gml_floors");
  std::filesystem::copy(fais_test::map_dir("test"), dir.path(), std::filesystem::copy_options::recursive);
  const auto gml = dir.path() / "map" / "map.gml";
  fais_test::replace_in_file(gml, R"(<rcr:building gml:id="956">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">)",
                             R"(<rcr:building gml:id="956">
      <gml:Face rcr:floors="4" rcr:buildingcode="2" rcr:importance="3">)");
  constexpr fais::EntityId kEdited = 956;
  constexpr int kFloors = 4;
  constexpr int kImportance = 3;

  const fais::Map sut = fais::gis::read_gml(gml);

  const fais::Building* b = sut.building(kEdited);
  REQUIRE(b != nullptr);
  REQUIRE(b->floors == kFloors);
  REQUIRE(b->material == fais::Material::kConcrete);
  REQUIRE(b->importance == kImportance);
  REQUIRE(b->total_area_m2() == kFloors * b->ground_area_m2);
}

}  // namespace
