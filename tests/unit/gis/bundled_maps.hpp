#pragma once
// The bundled maps (maps/{test,sakae,kobe,paris}), each loaded once per test process: Catch
// re-enters a TEST_CASE once per SECTION, and sakae/kobe/paris take ~0.1-0.3 s to load.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fais/gis/map_loader.hpp"
#include "gml_scan.hpp"

namespace fais_test {

/// What maps/README.md's table says of each bundled map, and its config/common.cfg random.seed.
struct BundledMapFacts {
  const char* name;
  std::size_t buildings, roads, nodes, edges;
  std::size_t fires, refuges, hydrants, gas_stations, brigades;
  std::int64_t seed;
};
inline constexpr BundledMapFacts kBundledMaps[] = {
    {"test", 37, 58, 315, 413, 1, 1, 0, 0, 1, 1023},
    {"sakae", 626, 1182, 6707, 9583, 7, 3, 53, 3, 48, 5},
    {"kobe", 757, 1602, 7693, 10267, 9, 4, 20, 7, 60, 534},
    {"paris", 1618, 3025, 14600, 20712, 15, 6, 60, 6, 90, 876589},
};

inline std::filesystem::path map_dir(const std::string& name) {
  return std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / name;
}

inline std::filesystem::path gml_file(const std::string& name) { return map_dir(name) / "map" / "map.gml"; }

/// load_map_folder of a bundled map.
inline const fais::World& bundled_world(const std::string& name) {
  static std::map<std::string, fais::World> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, fais::gis::load_map_folder(map_dir(name))).first;
  return it->second;
}

/// read_gml alone (floors and materials as the file says).
inline const fais::Map& bundled_gml(const std::string& name) {
  static std::map<std::string, fais::Map> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, fais::gis::read_gml(gml_file(name))).first;
  return it->second;
}

/// read_gml then read_scenario alone: no floors drawn, no fire station added, and the notes given.
struct MapWithScenario {
  fais::Map map;
  fais::Scenario scenario;
  std::vector<std::string> notes;
};
inline const MapWithScenario& bundled_scenario(const std::string& name) {
  static std::map<std::string, MapWithScenario> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    MapWithScenario m{bundled_gml(name), {}, {}};
    m.scenario = fais::gis::read_scenario(map_dir(name) / "map" / "scenario.xml", m.map,
                                          [&m](const std::string& note) { m.notes.push_back(note); });
    it = cache.emplace(name, std::move(m)).first;
  }
  return it->second;
}

/// The same map.gml through the test's own scanner.
inline const ScannedGml& scanned_gml(const std::string& name) {
  static std::map<std::string, ScannedGml> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, scan_gml(gml_file(name))).first;
  return it->second;
}

}  // namespace fais_test
