#pragma once
// The GIS core: reads a RoboCup Rescue map folder (map/map.gml, map/scenario.xml, config/*.cfg)
// into the world model, as the server's gis2.GMLWorldModelCreator and GisScenario do
// (rcrs-model.md 2.1-2.3). No DDS here; the gis process serves the result.
//
// Bad input throws fais::InputError with one line "<file>:<line>: <fault>".

#include <filesystem>
#include <optional>
#include <functional>
#include <string>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"

namespace fais::gis {

/// Receives one human-readable line for each decision the loader makes on the user's behalf
/// (ignored agent kinds, an added fire station).
using Notes = std::function<void(const std::string&)>;

/// Geometry only: nodes, edges, buildings and roads of a map.gml, in integer mm with the
/// minimum at 0,0. Floors and materials are as the file says.
Map read_gml(const std::filesystem::path& file);

/// The scenario on `map`: marks refuges, gas stations, centres and hydrants on the map's areas
/// and lists fires and agents. `tank_l` is a brigade's initial water (fire.tank.maximum).
Scenario read_scenario(const std::filesystem::path& file, Map& map, const Notes& notes = {});

/// Floors and materials drawn per building as gis.cfg says (gis.map.floor-placement.random,
/// gis.map.building-code-placement.random), from `seed`, in ascending building id order.
void place_floors_and_materials(Map& map, const Config& config, std::uint64_t seed);

/// Adds a fire station at a deterministic ordinary building when the scenario has none: the
/// ordinary, unignited building nearest the map's centre (lowest id on a tie). FAIS needs one.
void ensure_fire_station(Map& map, Scenario& scenario, const Notes& notes = {});

/// The config of a map folder: config/kernel.cfg (which includes every other file) if present,
/// else every config/*.cfg in name order.
Config load_map_config(const std::filesystem::path& map_dir);

/// Everything above, for a map folder. `scenario`, when given, replaces the folder's
/// map/scenario.xml (a run's --scenario FILE).
World load_map_folder(const std::filesystem::path& map_dir, const Notes& notes = {},
                      const std::optional<std::filesystem::path>& scenario = std::nullopt);

/// The figures `fais map` prints.
struct Summary {
  std::size_t buildings = 0, roads = 0, nodes = 0, edges = 0;
  std::size_t refuges = 0, hydrants = 0, gas_stations = 0, fires = 0, brigades = 0, stations = 0;
  std::size_t passable_edges = 0, graph_components = 0;
  double width_m = 0, height_m = 0;
  double ground_area_m2 = 0, floor_area_m2 = 0;
};
Summary summarise(const World& world);
std::string format_summary(const World& world, const Summary& s);

}  // namespace fais::gis
