#pragma once
// Scenarios made for a map (issue 15, item 3: `./fais scenario`), so that tournaments are not
// tuned to the one scenario each map ships with. From a seed: fires in ordinary buildings,
// refuges, gas stations and a fire station in other buildings, hydrants on roads, brigades on
// roads, each drawn without repetition; by default as many of each as the shipped scenario has.
// Written in the rcrs scenario format (rcrs-model.md 2.2) that read_scenario reads back.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/world.hpp"

namespace fais::gis {

struct ScenarioSpec {
  std::uint64_t seed = 1;
  int fires = -1;         ///< -1: as many as the shipped scenario
  int refuges = -1;
  int hydrants = -1;
  int gas_stations = -1;
  int brigades = -1;
  bool fire_station = true;  ///< one fire station (the team's station)
  /// All fires within this many metres (centroids) of the first; 0: anywhere on the map.
  double fire_cluster_m = 0;
  /// Fires at these buildings first (ordinary buildings of the map), the rest drawn as usual.
  std::vector<EntityId> fires_at;
  /// Brigades only on roads whose centroid is between these distances (m) from the nearest fire;
  /// none: anywhere. Makes a crowd converge on one fire (a traffic case).
  std::optional<std::pair<double, double>> brigades_from_fire_m;
};

/// A scenario for `map` (buildings and roads; `shipped` gives the default counts). Deterministic:
/// the same map, spec and seed give the same scenario. Throws fais::InputError when the map has
/// too few buildings or roads of a kind for what is asked (naming which).
Scenario make_scenario(const Map& map, const Scenario& shipped, const ScenarioSpec& spec);

/// The scenario as rcrs scenario XML: refuges, fires, hydrants, gas stations, the fire station,
/// then the brigades (their ids come from the file order, scenario_reader.cpp).
std::string scenario_xml(const Scenario& scenario);

}  // namespace fais::gis
