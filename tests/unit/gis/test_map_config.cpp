// fais::gis::load_map_config and the config side of load_map_folder on the bundled map folders:
// kernel.cfg and its !include tree (walked again here by plain line scanning), key: value,
// key = value and key +: value as the maps use them, and the fallback when kernel.cfg is absent.

#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <sstream>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "bundled_maps.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using fais_test::kBundledMaps;
using fais_test::map_dir;

/// Every line of a file with its '#' comment cut off and blanks trimmed, numbered from 1.
std::vector<std::pair<int, std::string>> cfg_lines(const fs::path& file) {
  std::istringstream in(fais_test::read_text(file));
  std::vector<std::pair<int, std::string>> out;
  std::string raw;
  for (int n = 1; std::getline(in, raw); ++n) {
    std::string line = raw.substr(0, raw.find('#'));
    line.erase(0, line.find_first_not_of(" \t\r"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (!line.empty()) out.emplace_back(n, line);
  }
  return out;
}

/// Files read when `file` is read: itself, then each !include in place, recursively.
std::vector<fs::path> include_tree(const fs::path& file) {
  std::vector<fs::path> out{file};
  for (const auto& [n, line] : cfg_lines(file)) {
    if (line.rfind("!include ", 0) != 0) continue;
    for (const fs::path& f : include_tree(file.parent_path() / line.substr(9))) out.push_back(f);
  }
  return out;
}

/// The values of `key +: value` lines of one file, in order, joined by spaces.
std::string appended_values(const fs::path& file, const std::string& key) {
  std::string out;
  for (const auto& [n, line] : cfg_lines(file)) {
    const std::string lead = key + " +:";
    if (line.rfind(lead, 0) != 0) continue;
    std::string value = line.substr(lead.size());
    value.erase(0, value.find_first_not_of(' '));
    out += (out.empty() ? "" : " ") + value;
  }
  return out;
}

/// The line of `file` that sets `key` with ':' or '=' (the first such line).
int line_setting(const fs::path& file, const std::string& key) {
  for (const auto& [n, line] : cfg_lines(file)) {
    if (line.rfind(key, 0) != 0) continue;
    const auto rest = line.find_first_not_of(' ', key.size());
    if (rest != std::string::npos && (line[rest] == ':' || line[rest] == '=')) return n;
  }
  throw std::runtime_error("test fixture: " + key + " not set in " + file.string());
}

TEST_CASE("load_map_config reads kernel.cfg and every file it includes, repeats too", "[unit][gis][config]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const auto expected = include_tree(map_dir(m.name) / "config" / "kernel.cfg");
    REQUIRE(expected.size() > 20);  // common.cfg alone comes in a dozen times

    const fais::Config sut = fais::gis::load_map_config(map_dir(m.name));

    REQUIRE(sut.files().size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      INFO("file " << i);
      REQUIRE(fs::weakly_canonical(sut.files()[i]) == fs::weakly_canonical(expected[i]));
    }
  }
}

TEST_CASE("load_map_config gives each map's random.seed from common.cfg with its line", "[unit][gis][config]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fs::path common = map_dir(m.name) / "config" / "common.cfg";
    const int expected_line = line_setting(common, "random.seed");

    const fais::Config sut = fais::gis::load_map_config(map_dir(m.name));

    REQUIRE(sut.get_int("random.seed", -1) == m.seed);
    REQUIRE(fs::weakly_canonical(sut.origin("random.seed")->file) == fs::weakly_canonical(common));
    REQUIRE(sut.origin("random.seed")->line == expected_line);
    REQUIRE(static_cast<std::int64_t>(fais_test::bundled_world(m.name).seed) == m.seed);
  }
}

TEST_CASE("load_map_config reads gis.cfg's weights whether written with ':' or '='", "[unit][gis][config]") {
  // test and paris write "key=value" (the additive rule, on a fresh key), sakae and kobe "key : value".
  struct Weights {
    const char* map;
    std::vector<std::int64_t> floors;  // floor-rate.1..
  };
  const Weights kWeights[] = {
      {"test", {2, 1, 1}}, {"sakae", {2, 1, 1}}, {"kobe", {2, 1, 1}}, {"paris", {100, 3, 6, 1, 1}}};
  const std::vector<std::int64_t> kCodes{75, 20, 5};
  const std::string kFloorKey = "gis.map.floor-placement.random";
  const std::string kCodeKey = "gis.map.building-code-placement.random";

  for (const Weights& w : kWeights) {
    INFO("map " << w.map);
    const fs::path gis = map_dir(w.map) / "config" / "gis.cfg";

    const fais::Config sut = fais::gis::load_map_config(map_dir(w.map));

    REQUIRE(sut.get_bool(kFloorKey, false));
    REQUIRE(sut.get_bool(kCodeKey, false));
    REQUIRE(sut.origin(kFloorKey)->line == line_setting(gis, kFloorKey));
    for (std::size_t i = 0; i < w.floors.size(); ++i) {
      REQUIRE(sut.get_int(kFloorKey + ".floor-rate." + std::to_string(i + 1), -1) == w.floors[i]);
    }
    for (std::size_t i = 0; i < kCodes.size(); ++i) {
      REQUIRE(sut.get_int(kCodeKey + ".code-rate." + std::to_string(i), -1) == kCodes[i]);
    }
    REQUIRE_FALSE(sut.contains("gis.map.max-floor"));
  }
}

TEST_CASE("load_map_config joins kernel.cfg's +: lines in order", "[unit][gis][config]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const std::string expected = appended_values(map_dir(m.name) / "config" / "kernel.cfg", "kernel.commandfilters");
    REQUIRE(std::count(expected.begin(), expected.end(), ' ') == 4);  // five filters

    const fais::Config sut = fais::gis::load_map_config(map_dir(m.name));

    REQUIRE(sut.get_string("kernel.commandfilters", "") == expected);
  }
}

TEST_CASE("load_map_config without kernel.cfg merges every .cfg in name order", "[unit][gis][config]") {
  const fais_test::TempDir dir("mapcfg_fallback");
  fais_test::write_text(dir / "config/b.cfg", "x: 2\nlist +: b\n");
  fais_test::write_text(dir / "config/a.cfg", "x: 1\nlist: a\nonly.a: yes\n");
  fais_test::write_text(dir / "config/notes.txt", "not a config line\n");
  constexpr std::int64_t kX = 2;
  const std::string kList = "a b";

  const fais::Config sut = fais::gis::load_map_config(dir.path());

  REQUIRE(sut.get_int("x", 0) == kX);
  REQUIRE(sut.get_string("list", "") == kList);
  REQUIRE(sut.get_bool("only.a", false));
  REQUIRE(sut.files().size() == 2);
  REQUIRE_THAT(sut.files()[0], EndsWith("a.cfg"));
  REQUIRE_THAT(sut.files()[1], EndsWith("b.cfg"));
}

TEST_CASE("load_map_config reads only kernel.cfg's tree when kernel.cfg is present", "[unit][gis][config]") {
  const fais_test::TempDir dir("mapcfg_kernel");
  fais_test::write_text(dir / "config/kernel.cfg", "!include z.cfg\nx: 1\n");
  fais_test::write_text(dir / "config/z.cfg", "z: 1\n");
  fais_test::write_text(dir / "config/stray.cfg", "stray: 1\nbroken line\n");

  const fais::Config sut = fais::gis::load_map_config(dir.path());

  REQUIRE(sut.contains("z"));
  REQUIRE_FALSE(sut.contains("stray"));
  REQUIRE(sut.files().size() == 2);
}

TEST_CASE("load_map_config without a config folder or a .cfg file is an InputError naming the folder",
          "[unit][gis][config]") {
  const fais_test::TempDir no_folder("mapcfg_none");
  const fais_test::TempDir empty("mapcfg_empty");
  fs::create_directories(empty / "config");
  fais_test::write_text(empty / "config/readme.txt", "x: 1\n");

  const std::string message_none = fais_test::input_error_of([&] { fais::gis::load_map_config(no_folder.path()); });
  const std::string message_empty = fais_test::input_error_of([&] { fais::gis::load_map_config(empty.path()); });

  REQUIRE_THAT(message_none, StartsWith((no_folder / "config").string()) && Contains("no config folder"));
  REQUIRE_THAT(message_empty, StartsWith((empty / "config").string()) && Contains("no .cfg files"));
}

TEST_CASE("load_map_folder opens the map and scenario gis.cfg names, by file name inside map/",
          "[unit][gis][config]") {
  const fais_test::TempDir dir("mapcfg_names");
  fs::copy(map_dir("test"), dir.path(), fs::copy_options::recursive);
  fs::rename(dir / "map/map.gml", dir / "map/city.gml");
  fs::rename(dir / "map/scenario.xml", dir / "map/start.xml");
  // The server author's absolute paths: only the file names count.
  fais_test::replace_in_file(dir / "config/gis.cfg", "gis.map.file : map.gml",
                             "gis.map.file : /home/ali/maps/city.gml");
  fais_test::replace_in_file(dir / "config/gis.cfg", "gis.map.scenario : scenario.xml",
                             "gis.map.scenario : ../elsewhere/start.xml");
  const fais::World& kBundled = fais_test::bundled_world("test");

  const fais::World sut = fais::gis::load_map_folder(dir.path());

  REQUIRE(sut.map.buildings == kBundled.map.buildings);
  REQUIRE(sut.map.roads == kBundled.map.roads);
  REQUIRE(sut.scenario.agents == kBundled.scenario.agents);
  REQUIRE(sut.seed == kBundled.seed);
}

TEST_CASE("load_map_folder names the world after its folder, trailing separator or not", "[unit][gis][config]") {
  const std::string kName = "test";

  const fais::World with_slash = fais::gis::load_map_folder(map_dir("test").string() + "/");
  const fais::World with_dot = fais::gis::load_map_folder(map_dir("test") / ".");

  REQUIRE(with_slash.map.name == kName);
  REQUIRE(with_dot.map.name == kName);
}

}  // namespace
