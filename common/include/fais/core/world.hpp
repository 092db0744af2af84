#pragma once
// The static world every process shares: the map's areas and the scenario placed on them.
// Plain data, no DDS: the GIS fills it from files, the transport layer copies it to and from the
// wire, and the kernel, simulators and agents read it (rcrs-model.md 2.1-2.3).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "fais/core/geometry.hpp"

namespace fais {

/// Entity ids are the GML ids; nodes, edges, buildings and roads share one id space.
using EntityId = std::int32_t;
inline constexpr EntityId kNoEntity = -1;

/// Fieryness as the server reports it (rcrs-model.md 1.10): 0 unburnt, 1 heating, 2 burning,
/// 3 inferno, 4 water-damaged, 5-7 put out after slight/moderate/severe damage, 8 burnt out.
inline constexpr int kInferno = 3;
/// Fieryness 1-3: a building on fire (heating, burning or inferno), the one rule everyone who
/// reads a fieryness number uses (the fire model has its own enum, sim_fire::on_fire).
inline constexpr bool is_burning(int fieryness) { return fieryness >= 1 && fieryness <= kInferno; }

/// One side of an area's outline. An edge with a neighbour is passable (a doorway, or a link
/// between two areas); one without is a wall.
struct AreaEdge {
  Point start;
  Point end;
  EntityId neighbour = kNoEntity;
  bool passable() const { return neighbour != kNoEntity; }
  friend bool operator==(const AreaEdge&, const AreaEdge&) = default;
};

/// What buildings and roads have in common: an outline and where it sits.
struct Area {
  EntityId id = kNoEntity;
  std::vector<Point> apexes;   ///< outline in order, first point not repeated
  std::vector<AreaEdge> edges; ///< edges[i] runs apexes[i] -> apexes[i+1]
  Point centroid;              ///< polygon centroid, rounded to mm
  double area_m2 = 0;          ///< exact |polygon area| in m^2
  friend bool operator==(const Area&, const Area&) = default;
};

/// Building material, the GML `rcr:buildingcode` (resq-fire's wooden/steel/concrete constants).
enum class Material : std::uint8_t { kWood = 0, kSteel = 1, kConcrete = 2 };

/// What the scenario made of a building.
enum class BuildingUse : std::uint8_t {
  kOrdinary,
  kRefuge,
  kGasStation,
  kFireStation,
  kPoliceOffice,
  kAmbulanceCentre,
};

struct Building : Area {
  int floors = 1;
  Material material = Material::kWood;
  int importance = 1;
  int ground_area_m2 = 0; ///< (int)|polygon area| as the server's GIS truncates it
  BuildingUse use = BuildingUse::kOrdinary;
  int total_area_m2() const { return ground_area_m2 * floors; }
  /// Entrances: the neighbours reached through this building's passable edges.
  std::vector<EntityId> entrances() const;
  friend bool operator==(const Building&, const Building&) = default;
};

struct Road : Area {
  bool hydrant = false;
  friend bool operator==(const Road&, const Road&) = default;
};

/// The map: every building and road, with a lookup by id.
struct Map {
  std::string name;
  std::vector<Building> buildings; ///< in ascending id order
  std::vector<Road> roads;         ///< in ascending id order
  std::size_t gml_node_count = 0;
  std::size_t gml_edge_count = 0;
  EntityId max_id = 0;             ///< largest GML id of any kind (node, edge, area)
  Point extent;                    ///< max corner in mm; the min corner is 0,0

  const Building* building(EntityId id) const;
  const Road* road(EntityId id) const;
  const Area* area(EntityId id) const;
  Building* building(EntityId id);
  Road* road(EntityId id);
  /// Rebuilds the id lookup; call after filling or reordering buildings and roads.
  void reindex();

private:
  struct Slot {
    bool is_building;
    std::size_t index;
  };
  std::unordered_map<EntityId, Slot> index_;
};

enum class AgentKind : std::uint8_t { kFireBrigade, kFireStation };

/// An agent the scenario places: a fire brigade at an area, or a fire station (a building that
/// is also an agent, with the building's id).
struct AgentStart {
  EntityId id = kNoEntity;
  AgentKind kind = AgentKind::kFireBrigade;
  EntityId location = kNoEntity;
  friend bool operator==(const AgentStart&, const AgentStart&) = default;
};

struct Refuge {
  EntityId building = kNoEntity;
  int bed_capacity = 1000;
  int refill_capacity = 1000;
  friend bool operator==(const Refuge&, const Refuge&) = default;
};

/// The scenario on a map (rcrs-model.md 2.2), restricted to what a fire-only world uses.
struct Scenario {
  std::vector<Refuge> refuges;
  std::vector<EntityId> fires;        ///< buildings ignited at cycle 0
  std::vector<EntityId> hydrants;     ///< roads
  std::vector<EntityId> gas_stations; ///< buildings
  std::vector<AgentStart> agents;     ///< fire stations first, then fire brigades, by id
  std::map<std::string, int> ignored; ///< other agent kinds read and left out, by element name
  bool fire_station_added = false;    ///< FAIS placed a station the file did not have
  std::size_t count(AgentKind kind) const;
};

/// The map, the scenario and where they came from.
struct World {
  Map map;
  Scenario scenario;
  std::uint64_t seed = 0; ///< random.seed of the map's config (or the run's --seed, which replaces it)
  /// Faults in the map folder that the loader tolerated as the server does, one line each
  /// ("<file>:<line>: ..."). Only where the files were read: not sent over DDS.
  std::vector<std::string> warnings;
};

}  // namespace fais
