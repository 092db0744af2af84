// Bad input to fais::gis::load_map_folder: the test map copied to a scratch folder, one fault
// written into its map.gml, scenario.xml or config, and the InputError checked to be one line
// "<file>:<line>: <fault>" naming the edited file, the edited line (or the element it belongs to)
// and the ids involved.

#include <catch2/catch.hpp>

#include <filesystem>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "bundled_maps.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

/// One fault: in `file` (relative to the map folder), the first `needle` at or after `anchor`
/// becomes `with`. The error must name the line of the first `report_at` at or after the anchor
/// in the edited text (the needle's own line when empty) and contain `fault`.
struct Fault {
  const char* file;
  const char* anchor;
  const char* needle;
  const char* with;
  const char* report_at;
  const char* fault;
};

/// The test map in a scratch folder.
class BrokenMap {
public:
  explicit BrokenMap(const std::string& tag) : dir_(tag) {
    fs::copy(fais_test::map_dir("test"), dir_.path(), fs::copy_options::recursive);
  }
  const fs::path& path() const { return dir_.path(); }

  /// Applies a fault and returns the line the error must name.
  int apply(const Fault& f) const {
    const fs::path file = dir_ / f.file;
    std::string text = fais_test::read_text(file);
    const auto anchor = text.find(f.anchor);
    if (anchor == std::string::npos) throw std::runtime_error(std::string("test fixture: no ") + f.anchor);
    const auto at = text.find(f.needle, anchor);
    if (at == std::string::npos) throw std::runtime_error(std::string("test fixture: no ") + f.needle);
    text.replace(at, std::string(f.needle).size(), f.with);
    fais_test::write_text(file, text);
    const auto report = *f.report_at ? text.find(f.report_at, anchor) : at;
    if (report == std::string::npos) throw std::runtime_error(std::string("test fixture: no ") + f.report_at);
    return fais_test::line_at(text, report);
  }

  std::string load_error() const {
    return fais_test::input_error_of([&] { fais::gis::load_map_folder(dir_.path()); });
  }

private:
  fais_test::TempDir dir_;
};

void require_one_line(const std::string& message) {
  REQUIRE(message != fais_test::kNoInputError);
  REQUIRE(message.find('\n') == std::string::npos);
}

/// Each fault in a fresh copy of the test map.
void require_faults(const std::string& tag, std::initializer_list<Fault> faults) {
  int i = 0;
  for (const Fault& f : faults) {
    INFO("fault: " << f.fault);
    const BrokenMap map(tag + "_" + std::to_string(i++));
    const int line = map.apply(f);
    const std::string where = (map.path() / f.file).string() + ":" + std::to_string(line) + ": ";

    const std::string message = map.load_error();

    CHECK(message.find('\n') == std::string::npos);  // CHECK: every row reports, not just the first
    CHECK_THAT(message, StartsWith(where) && Contains(f.fault));
  }
}

constexpr const char* kGml = "map/map.gml";
constexpr const char* kScenario = "map/scenario.xml";
// The fire, not the firebrigade elements (two of them in a comment) that also start "<rcr:fire".
constexpr const char* kFire = R"(<rcr:fire rcr:location="248"/>)";

TEST_CASE("map.gml reference to an unknown node or edge is an InputError naming the line and ids",
          "[unit][gis][bad_input]") {
  require_faults("bad_ref", {
      {kGml, R"(<gml:Edge gml:id="772">)", R"(xlink:href="#419")", R"(xlink:href="#999999")", "",
       "edge 772 refers to unknown node 999999"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(xlink:href="#564")", R"(xlink:href="#999999")", "",
       "area 956 refers to unknown edge 999999"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(xlink:href="#564")", R"(xlink:href="#abc")", "",
       "bad reference '#abc'"},
      // 419 is a node: a neighbour must be a building or road.
      {kGml, R"(<rcr:building gml:id="956">)", R"(rcr:neighbour="927")", R"(rcr:neighbour="419")",
       "<rcr:building", "area 956 has neighbour 419, which is not a building or road"},
      {kGml, R"(<rcr:road gml:id="927">)", R"(rcr:neighbour="956")", R"(rcr:neighbour="419")", "<rcr:road",
       "area 927 has neighbour 419, which is not a building or road"},
  });
}

TEST_CASE("map.gml bad number is an InputError naming the line and the text", "[unit][gis][bad_input]") {
  require_faults("bad_number", {
      {kGml, R"(<gml:Node gml:id="0">)", "83.160,43.160", "83.160,4x.160", "",
       "node 0 has bad coordinates '83.160,4x.160'"},
      {kGml, R"(<gml:Node gml:id="0">)", "83.160,43.160", "83.160", "", "node 0 has bad coordinates '83.160'"},
      {kGml, R"(<gml:Node gml:id="1">)", R"(gml:id="1")", R"(gml:id="1a")", "", "bad id '1a'"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(rcr:floors="1")", R"(rcr:floors="one")", "",
       "bad number 'one' in rcr:floors"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(rcr:floors="1")", R"(rcr:floors="0")", "",
       "building 956 has 0 floors"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(rcr:buildingcode="0")", R"(rcr:buildingcode="3")", "",
       "building 956 has building code 3, expected 0, 1 or 2"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(rcr:neighbour="927")", R"(rcr:neighbour="9x7")", "",
       "edge 772 has a bad neighbour '9x7'"},
  });
}

TEST_CASE("map.gml polygon of fewer than 3 edges is an InputError naming the area's face",
          "[unit][gis][bad_input]") {
  require_faults("bad_polygon", {
      {kGml, R"(<rcr:building gml:id="956">)",
       R"(<gml:directedEdge orientation="-" xlink:href="#564"/>
        <gml:directedEdge orientation="-" xlink:href="#563"/>
        <gml:directedEdge orientation="-" xlink:href="#562"/>)",
       "", "<gml:Face", "area 956 has 2 edges (a face of two points) with a passable edge to 927; a polygon needs 3 edges"},
      {kGml, R"(<rcr:building gml:id="956">)", R"(orientation="-" xlink:href="#564")",
       R"(orientation="*" xlink:href="#564")", "", "edge 564 has orientation '*', expected + or -"},
      {kGml, R"(<gml:Edge gml:id="772">)", R"(orientation="+" xlink:href="#771")",
       R"(orientation="-" xlink:href="#771")", "<gml:Edge", "edge 772 needs one '-' (start) and one '+' (end)"},
  });
}

TEST_CASE("map.gml duplicate id is an InputError naming the second element", "[unit][gis][bad_input]") {
  require_faults("bad_duplicate", {
      {kGml, R"(<gml:Node gml:id="1">)", R"(gml:id="1")", R"(gml:id="0")", "", "duplicate Node id 0"},
      {kGml, R"(<gml:Edge gml:id="110">)", R"(gml:id="110")", R"(gml:id="103")", "", "duplicate Edge id 103"},
      {kGml, R"(<rcr:building gml:id="957">)", R"(gml:id="957")", R"(gml:id="956")", "",
       "duplicate building id 956"},
      {kGml, R"(<rcr:road gml:id="927">)", R"(gml:id="927")", R"(gml:id="956")", "", "duplicate road id 956"},
  });
}

TEST_CASE("map.gml may reuse a node id as an edge id, as sakae does", "[unit][gis][bad_input]") {
  // The server keeps nodes, edges and areas in separate tables; sakae's GML relies on it.
  const fais_test::ScannedGml& scan = fais_test::scanned_gml("sakae");
  std::size_t shared = 0;
  for (const auto& [id, e] : scan.edges) shared += scan.nodes.count(id);
  constexpr std::size_t kSakaeShared = 47;

  const fais::Map& sut = fais_test::bundled_gml("sakae");

  REQUIRE(shared == kSakaeShared);
  REQUIRE(sut.gml_edge_count == scan.edges.size());
}

TEST_CASE("map.gml that is not well-formed XML is an InputError naming the line", "[unit][gis][bad_input]") {
  require_faults("bad_xml", {
      {kGml, R"(<gml:Edge gml:id="772">)", "</gml:Edge>", "</gml:Edgy>", "", "XML error"},
  });
}

TEST_CASE("scenario.xml location that is not an area of the right kind is an InputError naming the line",
          "[unit][gis][bad_input]") {
  require_faults("bad_location", {
      {kScenario, "<rcr:refuge", R"("255")", R"("999999")", "", "refuge at 999999: no building or road has that id"},
      // 419 is a node of the map, not an area.
      {kScenario, kFire, R"("248")", R"("419")", "", "fire at 419: no building or road has that id"},
      {kScenario, R"(<rcr:firebrigade rcr:location="256"/>)", R"("256")", R"("999999")", "",
       "firebrigade at 999999: no building or road"},
      {kScenario, "<rcr:refuge", R"("255")", R"("927")", "", "refuge at 927: location is a road, expected a building"},
      {kScenario, kFire, R"("248")", R"("927")", "", "fire at 927: location is a road, expected a building"},
      {kScenario, kFire, "<rcr:fire", R"(<rcr:hydrant rcr:location="248"/><rcr:fire)", "",
       "hydrant at 248: location is a building, expected a road"},
      {kScenario, kFire, "<rcr:fire", R"(<rcr:gasstation rcr:location="255"/><rcr:fire)", "",
       "gasstation at 255: building is already a refuge"},
  });
}

TEST_CASE("scenario.xml bad number, missing location, unknown element or namespace is an InputError",
          "[unit][gis][bad_input]") {
  require_faults("bad_scenario", {
      {kScenario, "<rcr:refuge", R"("255")", R"("25x")", "", "refuge: bad number '25x' in rcr:location"},
      {kScenario, "<rcr:refuge", R"(rcr:location="255")", R"(rcr:where="255")", "", "refuge has no location"},
      {kScenario, "<rcr:refuge", "<rcr:refuge", "<rcr:volcano", "", "unknown scenario element 'volcano'"},
      {kScenario, "<rcr:scenario", "urn:roborescue:map:scenario", "urn:roborescue:map:gml", "",
       "root element is not in namespace urn:roborescue:map:scenario"},
      // An element left open is found out at the root's end tag.
      {kScenario, kFire, "/>", ">", "</rcr:scenario>", "XML error"},
  });
}

TEST_CASE("config value of the wrong type is an InputError naming the cfg file, line and key",
          "[unit][gis][bad_input]") {
  require_faults("bad_cfg_type", {
      {"config/common.cfg", "random.seed:", "1023", "abc", "", "random.seed: expected an integer, got 'abc'"},
      {"config/gis.cfg", "gis.map.floor-placement.random=", "true", "maybe", "",
       "gis.map.floor-placement.random: expected true or false, got 'maybe'"},
      {"config/gis.cfg", "floor-rate.1=", "2", "2.5", "",
       "gis.map.floor-placement.random.floor-rate.1: expected an integer, got '2.5'"},
      {"config/gis.cfg", "code-rate.2=", "5", "-5", "",
       "gis.map.building-code-placement.random.code-rate.2: a weight cannot be negative"},
  });
}

TEST_CASE("config line without a separator or a missing include is an InputError naming the line",
          "[unit][gis][bad_input]") {
  require_faults("bad_cfg_syntax", {
      {"config/kernel.cfg", "kernel.timesteps: 300", "kernel.timesteps: 300", "kernel.timesteps 300", "",
       "expected 'key: value', got 'kernel.timesteps 300'"},
      {"config/kernel.cfg", "!include perception.cfg", "perception.cfg", "perceptions.cfg", "",
       "perceptions.cfg' does not exist"},
  });
}

TEST_CASE("missing map file, scenario file, config folder or map folder is an InputError naming it",
          "[unit][gis][bad_input]") {
  struct Missing {
    const char* remove;  // relative to the map folder
    const char* fault;
  };
  const Missing kMissing[] = {
      {"map/map.gml", "cannot open map file"},
      {"map/scenario.xml", "cannot open scenario file"},
      {"config", "no config folder in the map folder"},
  };
  for (const Missing& m : kMissing) {
    INFO("without " << m.remove);
    const BrokenMap map(std::string("missing_") + fs::path(m.remove).filename().string());
    fs::remove_all(map.path() / m.remove);

    const std::string message = map.load_error();

    require_one_line(message);
    REQUIRE_THAT(message, StartsWith((map.path() / m.remove).string() + ": ") && Contains(m.fault));
  }
  const fais_test::TempDir empty("missing_folder");
  const fs::path absent = empty / "no_such_map";

  const std::string message = fais_test::input_error_of([&] { fais::gis::load_map_folder(absent); });

  require_one_line(message);
  REQUIRE_THAT(message, StartsWith(absent.string() + ": ") && Contains("not a map folder"));
}

TEST_CASE("a missing included cfg is an InputError naming the including file and line", "[unit][gis][bad_input]") {
  const BrokenMap map("missing_include");
  fs::remove(map.path() / "config/resq-fire.cfg");
  const fs::path kernel = map.path() / "config/kernel.cfg";
  const int line = fais_test::line_of(kernel, "!include resq-fire.cfg");

  const std::string message = map.load_error();

  require_one_line(message);
  REQUIRE_THAT(message, StartsWith(kernel.string() + ":" + std::to_string(line) + ": ") &&
                            Contains("resq-fire.cfg' does not exist"));
}

}  // namespace
