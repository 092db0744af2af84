#pragma once
// The GIS core: reads a RoboCup Rescue map folder (map/map.gml, map/scenario.xml, config/*.cfg)
// into the world model, as the server's gis2.GMLWorldModelCreator and GisScenario do
// (rcrs-model.md 2.1-2.3). No DDS here; the gis process serves the result.
//
// Bad input throws fais::InputError with one line "<file>:<line>: <fault>".

#include <filesystem>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"

namespace fais::gis {

/// Receives one human-readable line for each decision the loader makes on the user's behalf
/// (ignored agent kinds, an added fire station), or for each warning.
using Notes = std::function<void(const std::string&)>;

/// How map.gml is read.
struct GmlOptions {
  /// fais.gis.round-coordinates. false (default, the server): metres -> mm is truncated, as
  /// GMLWorldModelCreator's (int) casts do. true: rounded to the nearest mm ("3.160" is
  /// 3159.999... in binary, so truncation moves such points by 1 mm).
  bool round_to_mm = false;
  /// Faults the server tolerates and so do we, one line each "<file>:<line>: <fault>; <what was
  /// done>" (a face whose consecutive edges leave a gap).
  Notes warnings;
};

/// Geometry only: nodes, edges, buildings and roads of a map.gml, in integer mm with the
/// minimum at 0,0. Floors and materials are as the file says. A face's outline is built as the
/// server's GML reader builds it: the first edge's start node, then every edge's end node.
Map read_gml(const std::filesystem::path& file, const GmlOptions& options = {});

/// The scenario on `map`: marks refuges, gas stations, centres and hydrants on the map's areas
/// and lists fires and agents. The same refuge, centre, gas station, hydrant or fire listed twice
/// counts once, as in the server (whose scenario keeps sets of ids), with one line to `warnings`.
Scenario read_scenario(const std::filesystem::path& file, Map& map, const Notes& notes = {}, const Notes& warnings = {});

/// Floors and materials drawn per building as gis.cfg says (gis.map.floor-placement.random,
/// gis.map.building-code-placement.random), from `seed`, in ascending building id order.
void place_floors_and_materials(Map& map, const Config& config, std::uint64_t seed);

/// Adds a fire station at a deterministic ordinary building when the scenario has none: the
/// ordinary, unignited building nearest the map's centre (lowest id on a tie). FAIS needs one.
void ensure_fire_station(Map& map, Scenario& scenario, const Notes& notes = {});

/// The config of a map folder: config/kernel.cfg (which includes every other file) if present,
/// else every config/*.cfg in name order. `seed`, when given, is set as random.seed (origin
/// "--seed"): one seed fixes the whole world, as the server's random.seed does.
Config load_map_config(const std::filesystem::path& map_dir, std::optional<std::uint64_t> seed = std::nullopt);

/// What load_map_folder needs besides the folder.
struct LoadOptions {
  std::optional<std::filesystem::path> scenario;  ///< replaces map/scenario.xml (a run's --scenario FILE)
  std::optional<std::uint64_t> seed;              ///< a run's --seed: exactly random.seed = seed
  Notes notes;                                    ///< decisions made on the user's behalf
  Notes warnings;                                 ///< tolerated faults, also kept in World::warnings
};

/// Everything above, for a map folder.
World load_map_folder(const std::filesystem::path& map_dir, const LoadOptions& options);
World load_map_folder(const std::filesystem::path& map_dir, const Notes& notes = {},
                      const std::optional<std::filesystem::path>& scenario = std::nullopt);

/// The figures `fais map` prints.
struct Summary {
  std::size_t buildings = 0, roads = 0, nodes = 0, edges = 0;
  std::size_t refuges = 0, hydrants = 0, gas_stations = 0, fires = 0, brigades = 0, stations = 0;
  std::size_t passable_edges = 0, graph_components = 0;
  std::size_t warnings = 0;  ///< faults tolerated as the server does (World::warnings)
  double width_m = 0, height_m = 0;
  double ground_area_m2 = 0, floor_area_m2 = 0;
};
Summary summarise(const World& world);
std::string format_summary(const World& world, const Summary& s);

}  // namespace fais::gis
