#include "fais/gis/scenario_maker.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"

namespace fais::gis {

namespace {

/// Draws `n` of `pool` without repetition, in draw order (a partial Fisher-Yates on a copy).
std::vector<EntityId> draw(std::vector<EntityId> pool, int n, std::mt19937_64& rng, const std::string& what) {
  if (n > static_cast<int>(pool.size())) {
    throw InputError("--" + what + " " + std::to_string(n) + ": the map has only " + std::to_string(pool.size()) + " places for them");
  }
  std::vector<EntityId> out;
  for (int i = 0; i < n; ++i) {
    std::uniform_int_distribution<std::size_t> pick(static_cast<std::size_t>(i), pool.size() - 1);
    std::swap(pool[static_cast<std::size_t>(i)], pool[pick(rng)]);
    out.push_back(pool[static_cast<std::size_t>(i)]);
  }
  return out;
}

int count_or(int wanted, std::size_t shipped) { return wanted >= 0 ? wanted : static_cast<int>(shipped); }

}  // namespace

Scenario make_scenario(const Map& map, const Scenario& shipped, const ScenarioSpec& spec) {
  // One generator per kind, each seeded from the spec's seed and the kind: asking for more
  // hydrants does not move the fires.
  auto rng_for = [&](std::uint64_t kind) { return std::mt19937_64(spec.seed * 1'000'003ULL + kind); };
  Scenario s;
  std::set<EntityId> taken;  // buildings used for something
  std::vector<EntityId> buildings;
  for (const Building& b : map.buildings) buildings.push_back(b.id);
  auto free_buildings = [&] {
    std::vector<EntityId> out;
    for (const EntityId b : buildings) {
      if (!taken.contains(b)) out.push_back(b);
    }
    return out;
  };

  auto rng = rng_for(1);
  for (const EntityId r : draw(free_buildings(), count_or(spec.refuges, shipped.refuges.size()), rng, "refuges")) {
    s.refuges.push_back(Refuge{r});
    taken.insert(r);
  }
  rng = rng_for(2);
  for (const EntityId g : draw(free_buildings(), count_or(spec.gas_stations, shipped.gas_stations.size()), rng, "gas-stations")) {
    s.gas_stations.push_back(g);
    taken.insert(g);
  }
  if (spec.fire_station) {
    rng = rng_for(3);
    const EntityId station = draw(free_buildings(), 1, rng, "fire-station").front();
    s.agents.push_back({station, AgentKind::kFireStation, station});
    taken.insert(station);
  }
  rng = rng_for(4);
  const int fires = count_or(spec.fires, shipped.fires.size());
  if (fires > 0) {
    std::vector<EntityId> pool = free_buildings();
    if (fires > static_cast<int>(pool.size())) {
      throw InputError("--fires " + std::to_string(fires) + ": the map has only " + std::to_string(pool.size()) + " buildings left for them");
    }
    if (spec.fires_at.size() > static_cast<std::size_t>(fires)) {
      throw InputError("--fire-at: " + std::to_string(spec.fires_at.size()) + " buildings named, but --fires is " + std::to_string(fires));
    }
    // The named fires, else one drawn; the first is the cluster's centre.
    const std::vector<EntityId> first_fires = spec.fires_at.empty() ? draw(pool, 1, rng, "fires") : spec.fires_at;
    for (const EntityId at : first_fires) {
      if (map.building(at) == nullptr || taken.contains(at)) {
        throw InputError("--fire-at " + std::to_string(at) + ": not an ordinary building of " + map.name + " left free for a fire");
      }
      s.fires.push_back(at);
      taken.insert(at);
    }
    const EntityId first = first_fires.front();
    pool = free_buildings();
    if (spec.fire_cluster_m > 0) {
      const Point at = map.building(first)->centroid;
      std::erase_if(pool, [&](EntityId b) { return distance_mm(map.building(b)->centroid, at) > spec.fire_cluster_m * 1000; });
    }
    const int rest = fires - static_cast<int>(s.fires.size());
    if (rest > static_cast<int>(pool.size())) {
      throw InputError("--fires " + std::to_string(fires) + " within " + std::to_string(static_cast<int>(spec.fire_cluster_m)) +
                       " m: only " + std::to_string(pool.size() + 1) + " buildings lie that near the first");
    }
    for (const EntityId f : draw(pool, rest, rng, "fires")) {
      s.fires.push_back(f);
      taken.insert(f);
    }
  }
  std::vector<EntityId> roads;
  for (const Road& r : map.roads) roads.push_back(r.id);
  rng = rng_for(5);
  s.hydrants = draw(roads, count_or(spec.hydrants, shipped.hydrants.size()), rng, "hydrants");
  std::vector<EntityId> stands = roads;
  if (spec.brigades_from_fire_m) {
    const auto [low, high] = *spec.brigades_from_fire_m;
    std::erase_if(stands, [&](EntityId r) {
      double nearest = 1e18;
      for (const EntityId f : s.fires) nearest = std::min(nearest, distance_mm(map.road(r)->centroid, map.building(f)->centroid));
      return nearest < low * 1000 || nearest > high * 1000;
    });
  }
  rng = rng_for(6);
  EntityId next = map.max_id + 1;  // as scenario_reader numbers them
  const int brigades = count_or(spec.brigades, shipped.count(AgentKind::kFireBrigade));
  // Brigades may share a road (as in shipped scenarios): drawn with repetition when there are
  // fewer places than brigades.
  for (int i = 0; i < brigades; ++i) {
    if (stands.empty()) throw InputError("--brigades: no road lies within the distance asked from the fires");
    std::uniform_int_distribution<std::size_t> pick(0, stands.size() - 1);
    s.agents.push_back({next++, AgentKind::kFireBrigade, stands[pick(rng)]});
  }
  return s;
}

std::string scenario_xml(const Scenario& scenario) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\n<scenario:scenario xmlns:scenario=\"urn:roborescue:map:scenario\">\n";
  auto element = [&](const char* kind, EntityId at) { xml << "  <scenario:" << kind << " scenario:location=\"" << at << "\"/>\n"; };
  for (const Refuge& r : scenario.refuges) element("refuge", r.building);
  for (const EntityId f : scenario.fires) element("fire", f);
  for (const EntityId h : scenario.hydrants) element("hydrant", h);
  for (const EntityId g : scenario.gas_stations) element("gasstation", g);
  for (const AgentStart& a : scenario.agents) {
    if (a.kind == AgentKind::kFireStation) element("firestation", a.location);
  }
  for (const AgentStart& a : scenario.agents) {
    if (a.kind == AgentKind::kFireBrigade) element("firebrigade", a.location);
  }
  xml << "</scenario:scenario>\n";
  return xml.str();
}

}  // namespace fais::gis
