// Where the loader follows the server's rules rather than rejecting or second-guessing the input:
// --seed is exactly random.seed (and so reseeds floors and materials), a face whose edges leave a
// gap is built as the server builds it (with one warning), an entry listed twice in scenario.xml
// counts once (with one warning), `fais map` prints those warnings, and map metres become mm by
// truncation unless fais.gis.round-coordinates says otherwise.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "bundled_maps.hpp"
#include "fais_map_run.hpp"
#include "fais/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::Material;
using fais::Point;

/// Floors and material of every building, by id.
using City = std::map<fais::EntityId, std::pair<int, Material>>;
City city(const fais::Map& map) {
  City out;
  for (const fais::Building& b : map.buildings) out[b.id] = {b.floors, b.material};
  return out;
}

/// A bundled map copied to a scratch folder, to be edited.
class MapCopy {
public:
  MapCopy(const std::string& map, const std::string& tag) : dir_(tag) {
    fs::copy(fais_test::map_dir(map), dir_.path(), fs::copy_options::recursive);
  }
  const fs::path& path() const { return dir_.path(); }
  fs::path operator/(const std::string& name) const { return dir_ / name; }

private:
  fais_test::TempDir dir_;
};

fais::World load_collecting(const fs::path& dir, std::vector<std::string>& warnings,
                            std::optional<std::uint64_t> seed = std::nullopt) {
  fais::gis::LoadOptions options;
  options.seed = seed;
  options.warnings = [&warnings](const std::string& w) { warnings.push_back(w); };
  return fais::gis::load_map_folder(dir, options);
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += "\n  " + l;
  return out;
}

void require_same_scenario(const fais::Scenario& a, const fais::Scenario& b) {
  REQUIRE(a.refuges == b.refuges);
  REQUIRE(a.fires == b.fires);
  REQUIRE(a.hydrants == b.hydrants);
  REQUIRE(a.gas_stations == b.gas_stations);
  REQUIRE(a.agents == b.agents);
  REQUIRE(a.ignored == b.ignored);
  REQUIRE(a.fire_station_added == b.fire_station_added);
}

// ---- a, b: the seed ----------------------------------------------------------------------------

TEST_CASE("LoadOptions.seed reseeds floors and materials: two seeds give two cities",
          "[unit][gis][server_rules]") {
  // sakae's gis.cfg randomises both floors and building codes.
  fais::gis::LoadOptions five, six;
  five.seed = 5;
  six.seed = 6;

  const fais::World a = fais::gis::load_map_folder(fais_test::map_dir("sakae"), five);
  const fais::World b = fais::gis::load_map_folder(fais_test::map_dir("sakae"), six);

  REQUIRE(a.seed == 5);
  REQUIRE(b.seed == 6);
  const City ca = city(a.map), cb = city(b.map);
  std::size_t floors_differ = 0, materials_differ = 0;
  for (const auto& [id, drawn] : ca) {
    floors_differ += cb.at(id).first != drawn.first;
    materials_differ += cb.at(id).second != drawn.second;
  }
  // Independent draws: floors agree with p = 1/4+1/16+1/16 = 0.375, codes with 0.605 (of 626).
  REQUIRE(floors_differ > a.map.buildings.size() / 4);
  REQUIRE(materials_differ > a.map.buildings.size() / 8);
  // Geometry and scenario do not depend on the seed.
  REQUIRE(a.map.buildings.size() == b.map.buildings.size());
  for (std::size_t i = 0; i < a.map.buildings.size(); ++i) REQUIRE(a.map.buildings[i].apexes == b.map.buildings[i].apexes);
  require_same_scenario(a.scenario, b.scenario);
}

TEST_CASE("LoadOptions.seed S gives the world of a config whose random.seed is S", "[unit][gis][server_rules]") {
  constexpr std::uint64_t kSeed = 77;  // the test map's own random.seed is 1023
  const MapCopy copy("test", "server_rules_seed");
  fais_test::replace_in_file(copy / "config/common.cfg", "random.seed: 1023", "random.seed: " + std::to_string(kSeed));
  fais::gis::LoadOptions with_seed;
  with_seed.seed = kSeed;

  const fais::World by_option = fais::gis::load_map_folder(fais_test::map_dir("test"), with_seed);
  const fais::World by_config = fais::gis::load_map_folder(copy.path(), fais::gis::LoadOptions{});

  REQUIRE(by_option.seed == kSeed);
  REQUIRE(by_config.seed == kSeed);
  REQUIRE(by_option.map.buildings == by_config.map.buildings);  // floors, material, apexes, edges, use...
  REQUIRE(by_option.map.roads == by_config.map.roads);
  require_same_scenario(by_option.scenario, by_config.scenario);
  // ...and the seed did something: the map's own random.seed gives another city.
  const fais::World& own = fais_test::bundled_world("test");
  REQUIRE(own.seed == 1023);
  REQUIRE(city(own.map) != city(by_option.map));
  // The option is recorded as random.seed, set by "--seed".
  const fais::Config config = fais::gis::load_map_config(fais_test::map_dir("test"), kSeed);
  REQUIRE(config.get_int("random.seed", 0) == static_cast<std::int64_t>(kSeed));
  REQUIRE(config.origin("random.seed")->file == "--seed");
}

// ---- c, e: a face whose edges leave a gap -------------------------------------------------------

/// Building 956 of the test map: sides 772- (771->419), 564- (419->416), 563- (416->417),
/// 562- (417->418), 773- (418->771). Its third side becomes 566- (415->413): side 2 ends at 416
/// but side 3 starts at 415 (and side 3 ends at 413 but side 4 starts at 417).
struct GapMap {
  MapCopy copy{"test", "server_rules_gap"};
  fs::path gml = copy / "map/map.gml";
  int face_line = 0;

  GapMap() {
    std::string text = fais_test::read_text(gml);
    const auto building = text.find(R"(<rcr:building gml:id="956">)");
    const std::string from = R"(<gml:directedEdge orientation="-" xlink:href="#563"/>)";
    const auto at = text.find(from, building);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find("</rcr:building>", building) > at);
    text.replace(at, from.size(), R"(<gml:directedEdge orientation="-" xlink:href="#566"/>)");
    fais_test::write_text(gml, text);
    face_line = fais_test::line_at(text, text.find("<gml:Face", building));
  }
};

/// The test map with a road of one edge (Montreal1's road 41271 is one: a point), and optionally
/// building 956's passable edge pointing at it.
struct PointRoadMap {
  MapCopy copy{"test", "server_rules_point_road"};
  fs::path gml = copy / "map/map.gml";
  int face_line = 0;

  explicit PointRoadMap(bool named_as_neighbour) {
    std::string text = fais_test::read_text(gml);
    const auto end = text.find("</rcr:roadlist>");
    REQUIRE(end != std::string::npos);
    text.insert(end, "<rcr:road gml:id=\"99001\">\n<gml:Face>\n<gml:directedEdge orientation=\"+\" xlink:href=\"#564\"/>\n"
                     "</gml:Face>\n</rcr:road>\n");
    face_line = fais_test::line_at(text, text.find("<gml:Face", end));
    if (named_as_neighbour) {
      const auto building = text.find(R"(<rcr:building gml:id="956">)");
      const auto at = text.find(R"(rcr:neighbour="927")", building);
      text.replace(at, std::string(R"(rcr:neighbour="927")").size(), R"(rcr:neighbour="99001")");
    }
    fais_test::write_text(gml, text);
  }
};

TEST_CASE("A face of one edge that nothing can reach is left out with one warning naming its line",
          "[unit][gis][server_rules]") {
  const PointRoadMap sut_map(false);
  std::vector<std::string> warnings;

  const fais::World sut = load_collecting(sut_map.copy.path(), warnings);

  INFO("warnings: " << join(warnings));
  REQUIRE(warnings.size() == 1);
  REQUIRE_THAT(warnings[0], StartsWith(sut_map.gml.string() + ":" + std::to_string(sut_map.face_line) + ": ") &&
                                Contains("area 99001 has 1 edge (a face of one point)") && Contains("left out"));
  REQUIRE(sut.map.area(99001) == nullptr);
  const fais::World& bundled = fais_test::bundled_world("test");
  REQUIRE(sut.map.roads == bundled.map.roads);
  REQUIRE(sut.map.buildings == bundled.map.buildings);
}

TEST_CASE("An area that names a left-out face as its neighbour is an InputError saying so",
          "[unit][gis][server_rules]") {
  const PointRoadMap sut_map(true);

  const std::string error = fais_test::input_error_of([&] { fais::gis::load_map_folder(sut_map.copy.path()); });

  REQUIRE_THAT(error, Contains("area 956 has neighbour 99001, a degenerate face (" + sut_map.gml.string() + ":"));
}

TEST_CASE("A face whose edges leave a gap loads with one warning and the server's outline",
          "[unit][gis][server_rules]") {
  const GapMap gap;
  // The expected outline from the file itself: node ids from the edges, metres -> mm truncated.
  const fais_test::ScannedGml scan = fais_test::scan_gml(gap.gml);
  const auto mm = [&](long node) {
    const auto& [x, y] = scan.nodes.at(node);
    return Point{static_cast<std::int32_t>((x - scan.min_x) * 1000.0), static_cast<std::int32_t>((y - scan.min_y) * 1000.0)};
  };
  const auto it = std::find_if(scan.areas.begin(), scan.areas.end(), [](const auto& a) { return a.id == 956; });
  REQUIRE(it != scan.areas.end());
  std::vector<std::pair<long, long>> sides;  // (from, to) node of each side, in the face's order
  for (const fais_test::ScannedSide& s : it->sides) {
    const auto& [minus, plus] = scan.edges.at(s.edge);
    sides.emplace_back(s.forward ? minus : plus, s.forward ? plus : minus);
  }
  REQUIRE(sides == std::vector<std::pair<long, long>>{{771, 419}, {419, 416}, {415, 413}, {417, 418}, {418, 771}});
  std::vector<Point> expected_outline{mm(sides[0].first)};
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) expected_outline.push_back(mm(sides[i].second));
  std::vector<std::string> warnings;

  const fais::World sut = load_collecting(gap.copy.path(), warnings);

  INFO("warnings: " << join(warnings));
  REQUIRE(warnings.size() == 1);
  REQUIRE(sut.warnings == warnings);
  REQUIRE_THAT(warnings[0], StartsWith(gap.gml.string() + ":" + std::to_string(gap.face_line) + ": ") &&
                                Contains("polygon of area 956 does not close") &&
                                Contains("edge 2 ends at node 416 but edge 3 starts at node 415") &&
                                Contains("as the server does"));
  const fais::Building* b = sut.map.building(956);
  REQUIRE(b != nullptr);
  REQUIRE(b->apexes == expected_outline);
  // Side 3's own start (415) is not in the outline: its place is side 2's end (416).
  REQUIRE(std::find(b->apexes.begin(), b->apexes.end(), mm(415)) == b->apexes.end());
  // Each side keeps its own two ends.
  REQUIRE(b->edges.size() == sides.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    INFO("side " << i + 1);
    REQUIRE(b->edges[i].start == mm(sides[i].first));
    REQUIRE(b->edges[i].end == mm(sides[i].second));
  }
  REQUIRE(b->edges[0].neighbour == 927);
  // Every other area loaded as in the bundled map.
  const fais::World& bundled = fais_test::bundled_world("test");
  REQUIRE(bundled.warnings.empty());
  REQUIRE(sut.map.roads == bundled.map.roads);
  for (const fais::Building& other : bundled.map.buildings) {
    if (other.id != 956) REQUIRE(sut.map.building(other.id)->apexes == other.apexes);
  }
  REQUIRE(bundled.map.building(956)->apexes != b->apexes);
}

TEST_CASE("read_gml on a gap gives the warning to GmlOptions.warnings, one per face", "[unit][gis][server_rules]") {
  const GapMap gap;
  std::vector<std::string> warnings;
  fais::gis::GmlOptions options;
  options.warnings = [&warnings](const std::string& w) { warnings.push_back(w); };

  const fais::Map sut = fais::gis::read_gml(gap.gml, options);

  REQUIRE(warnings.size() == 1);  // two gaps in the face (after sides 2 and 3), one warning
  REQUIRE_THAT(warnings[0], StartsWith(gap.gml.string() + ":" + std::to_string(gap.face_line) + ": "));
  REQUIRE(sut.building(956)->apexes.size() == 5);
  REQUIRE_NOTHROW(fais::gis::read_gml(gap.gml));  // no sink for warnings: still loads
}

// ---- d: an entry listed twice in scenario.xml -----------------------------------------------------

/// Inserts `lines` (each a full element) before the test scenario's fire and returns the line
/// number of each inserted element.
std::vector<int> insert_before_fire(const fs::path& scenario, const std::vector<std::string>& lines) {
  std::string text = fais_test::read_text(scenario);
  const std::string fire = R"(<rcr:fire rcr:location="248"/>)";
  const auto at = text.find(fire);
  REQUIRE(at != std::string::npos);
  std::string block;
  for (const std::string& l : lines) block += l + "\n  ";
  text.insert(at, block);
  fais_test::write_text(scenario, text);
  std::vector<int> out;
  std::size_t from = at;
  for (const std::string& l : lines) {
    const auto p = text.find(l, from);
    out.push_back(fais_test::line_at(text, p));
    from = p + l.size();
  }
  return out;
}

TEST_CASE("A fire station listed twice is one fire station, with one warning naming the second line",
          "[unit][gis][server_rules]") {
  // 956 is an ordinary building of the test map; the test scenario has no fire station (FAIS adds
  // one when loading the bundled map).
  const MapCopy copy("test", "server_rules_station");
  const fs::path scenario = copy / "map/scenario.xml";
  const std::string kStation = R"(<rcr:firestation rcr:location="956"/>)";
  const std::vector<int> lines = insert_before_fire(scenario, {kStation, kStation});
  std::vector<std::string> warnings;

  const fais::World sut = load_collecting(copy.path(), warnings);

  INFO("warnings: " << join(warnings));
  REQUIRE(sut.scenario.count(fais::AgentKind::kFireStation) == 1);
  REQUIRE_FALSE(sut.scenario.fire_station_added);
  REQUIRE(sut.scenario.agents.front() == fais::AgentStart{956, fais::AgentKind::kFireStation, 956});
  REQUIRE(sut.map.building(956)->use == fais::BuildingUse::kFireStation);
  REQUIRE(warnings.size() == 1);
  REQUIRE(sut.warnings == warnings);
  REQUIRE_THAT(warnings[0], StartsWith(scenario.string() + ":" + std::to_string(lines[1]) + ": ") &&
                                Contains("firestation at 956 is listed again") && Contains("counted once"));
  REQUIRE(fais_test::bundled_world("test").scenario.fire_station_added);
}

TEST_CASE("A refuge listed twice is one refuge, with one warning naming the second line",
          "[unit][gis][server_rules]") {
  const MapCopy copy("test", "server_rules_refuge");
  const fs::path scenario = copy / "map/scenario.xml";
  const int first = fais_test::line_of(scenario, R"(<rcr:refuge rcr:location="255"/>)");
  const std::vector<int> lines = insert_before_fire(scenario, {R"(<rcr:refuge rcr:location="255"/>)"});
  REQUIRE(lines[0] > first);
  std::vector<std::string> warnings;

  const fais::World sut = load_collecting(copy.path(), warnings);

  INFO("warnings: " << join(warnings));
  REQUIRE(sut.scenario.refuges.size() == 1);
  REQUIRE(sut.scenario.refuges[0].building == 255);
  REQUIRE(sut.map.building(255)->use == fais::BuildingUse::kRefuge);
  REQUIRE(warnings.size() == 1);
  REQUIRE_THAT(warnings[0], StartsWith(scenario.string() + ":" + std::to_string(lines[0]) + ": ") &&
                                Contains("refuge at 255 is listed again"));
  REQUIRE(fais::gis::summarise(sut).refuges == 1);
  REQUIRE(fais::gis::summarise(sut).warnings == 1);
}

TEST_CASE("Two different uses of one building are still an InputError", "[unit][gis][server_rules]") {
  const MapCopy copy("test", "server_rules_two_uses");
  const fs::path scenario = copy / "map/scenario.xml";
  const std::vector<int> lines = insert_before_fire(scenario, {R"(<rcr:firestation rcr:location="255"/>)"});

  const std::string message = fais_test::input_error_of([&] { fais::gis::load_map_folder(copy.path()); });

  REQUIRE_THAT(message, StartsWith(scenario.string() + ":" + std::to_string(lines[0]) + ": ") &&
                            Contains("firestation at 255") && Contains("already a refuge"));
}

// ---- e: fais map prints the warnings ------------------------------------------------------------


TEST_CASE("fais map on a map with a gap prints the warning and counts it, and exits 0", "[unit][gis][server_rules]") {
  const GapMap gap;
  const std::string kWarning = "warning: " + gap.gml.string() + ":" + std::to_string(gap.face_line) +
                               ": polygon of area 956 does not close";

  const fais_test::FaisMapRun sut = fais_test::run_fais_map({gap.copy.path().string()});
  const fais_test::FaisMapRun clean = fais_test::run_fais_map({fais_test::map_dir("test").string()});

  INFO("stdout:\n" << sut.out << "stderr:\n" << sut.err);
  REQUIRE(sut.exit_code == fais::kExitOk);
  REQUIRE(sut.err.empty());
  const auto out = fais_test::lines_of(sut.out);
  REQUIRE(std::count_if(out.begin(), out.end(), [](const std::string& l) { return l.rfind("warning: ", 0) == 0; }) == 1);
  REQUIRE(std::any_of(out.begin(), out.end(), [&](const std::string& l) { return l.rfind(kWarning, 0) == 0; }));
  REQUIRE(std::any_of(out.begin(), out.end(), [](const std::string& l) { return l.rfind("  warnings       1", 0) == 0; }));
  REQUIRE(std::any_of(out.begin(), out.end(), [](const std::string& l) { return l.rfind("  buildings      37", 0) == 0; }));
  // The clean map: no warning line, a count of 0.
  REQUIRE(clean.exit_code == fais::kExitOk);
  REQUIRE_THAT(clean.out, !Contains("warning: ") && Contains("\n  warnings       0\n"));
}

// ---- f: metres -> mm -----------------------------------------------------------------------------

TEST_CASE("fais.gis.round-coordinates: the default truncates metres to mm as the server, true rounds",
          "[unit][gis][server_rules]") {
  // The test map's minimum is (-30, -20). Node 0 moves to (83.1239, 43.2001): 113123.9 mm and
  // 63200.1 mm past it, so x truncates to 113123 and rounds to 113124; y is 63200 either way.
  const MapCopy copy("test", "server_rules_round");
  const fs::path gml = copy / "map/map.gml";
  fais_test::replace_in_file(gml, "<gml:coordinates>83.160,43.160</gml:coordinates>",
                             "<gml:coordinates>83.1239,43.2001</gml:coordinates>");
  const fais_test::ScannedGml scan = fais_test::scan_gml(gml);
  REQUIRE(scan.min_x == -30.0);
  REQUIRE(scan.min_y == -20.0);
  const Point kTruncated{113123, 63200}, kRounded{113124, 63200};
  const auto has_apex = [](const fais::Map& m, Point p) {
    std::size_t n = 0;
    for (const fais::Building& b : m.buildings) n += std::count(b.apexes.begin(), b.apexes.end(), p);
    for (const fais::Road& r : m.roads) n += std::count(r.apexes.begin(), r.apexes.end(), p);
    return n;
  };
  fais::gis::GmlOptions rounding;
  rounding.round_to_mm = true;

  const fais::Map truncated = fais::gis::read_gml(gml);
  const fais::Map rounded = fais::gis::read_gml(gml, rounding);
  const fais::World default_world = fais::gis::load_map_folder(copy.path());
  {
    std::string cfg = fais_test::read_text(copy / "config/gis.cfg");
    fais_test::write_text(copy / "config/gis.cfg", cfg + "\nfais.gis.round-coordinates: true\n");
  }
  const fais::World rounded_world = fais::gis::load_map_folder(copy.path());

  REQUIRE_FALSE(fais::gis::GmlOptions{}.round_to_mm);
  REQUIRE(has_apex(truncated, kTruncated) > 0);
  REQUIRE(has_apex(truncated, kRounded) == 0);
  REQUIRE(has_apex(rounded, kRounded) > 0);
  REQUIRE(has_apex(rounded, kTruncated) == 0);
  REQUIRE(has_apex(default_world.map, kTruncated) == has_apex(truncated, kTruncated));
  REQUIRE(has_apex(default_world.map, kRounded) == 0);
  REQUIRE(has_apex(rounded_world.map, kRounded) == has_apex(rounded, kRounded));
  REQUIRE(has_apex(rounded_world.map, kTruncated) == 0);
}

}  // namespace
