#include "fais/core/world.hpp"

#include <algorithm>

namespace fais {

std::vector<EntityId> Building::entrances() const {
  std::vector<EntityId> out;
  for (const AreaEdge& e : edges) {
    if (e.passable() && std::find(out.begin(), out.end(), e.neighbour) == out.end()) {
      out.push_back(e.neighbour);
    }
  }
  return out;
}

void Map::reindex() {
  index_.clear();
  index_.reserve(buildings.size() + roads.size());
  for (std::size_t i = 0; i < buildings.size(); ++i) index_[buildings[i].id] = {true, i};
  for (std::size_t i = 0; i < roads.size(); ++i) index_[roads[i].id] = {false, i};
}

const Building* Map::building(EntityId id) const {
  auto it = index_.find(id);
  return it != index_.end() && it->second.is_building ? &buildings[it->second.index] : nullptr;
}

const Road* Map::road(EntityId id) const {
  auto it = index_.find(id);
  return it != index_.end() && !it->second.is_building ? &roads[it->second.index] : nullptr;
}

Building* Map::building(EntityId id) {
  return const_cast<Building*>(static_cast<const Map*>(this)->building(id));
}

Road* Map::road(EntityId id) { return const_cast<Road*>(static_cast<const Map*>(this)->road(id)); }

const Area* Map::area(EntityId id) const {
  if (const Building* b = building(id)) return b;
  return road(id);
}

std::size_t Scenario::count(AgentKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(agents.begin(), agents.end(), [kind](const AgentStart& a) { return a.kind == kind; }));
}

}  // namespace fais
