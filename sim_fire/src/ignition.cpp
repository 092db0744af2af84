// The server's ignition simulator (rcrs-model.md 1.12): the shuffled order, the Poisson draws and
// the gas-station explosions. IgnitionConfig::from is with FireConfig::from (fire_standalone.cpp).

#include "fais/sim_fire/ignition.hpp"

#include <algorithm>
#include <cmath>

#include "fais/core/error.hpp"

namespace fais::sim_fire {

const char* to_string(IgnitionCause cause) {
  switch (cause) {
    case IgnitionCause::kScenario: return "scenario";
    case IgnitionCause::kRandom: return "random";
    case IgnitionCause::kGasStation: return "gas_station";
    case IgnitionCause::kSpread: return "spread";
  }
  return "unknown";
}

IgnitionModel::IgnitionModel(const Map& map, const Scenario& scenario, IgnitionConfig config, std::uint64_t seed)
    : config_(config), poisson_random_(static_cast<std::int64_t>(seed)) {
  // RandomIgnitionModel: Collections.shuffle(buildings, new Random(seed)), which swaps element
  // i-1 with nextInt(i) for i = size down to 2. Its PoissonGenerator has a Random(seed) of its own.
  order_.resize(map.buildings.size());
  ids_.resize(map.buildings.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i, ids_[i] = map.buildings[i].id;
  JavaRandom shuffle(static_cast<std::int64_t>(seed));
  for (std::size_t i = order_.size(); i > 1; --i)
    std::swap(order_[i - 1], order_[static_cast<std::size_t>(shuffle.next_int(static_cast<std::int32_t>(i)))]);

  std::vector<EntityId> stations = scenario.gas_stations;  // the reader marks each building's use from it
  std::sort(stations.begin(), stations.end());
  stations.erase(std::unique(stations.begin(), stations.end()), stations.end());
  // getObjectsInRange(station, range): every building whose location (the centroid) is at most the
  // range from the station's, the station itself included (already on fire, so it stays as it is).
  const double range = config_.gas_station_range_mm;
  for (const EntityId id : stations) {
    const auto at = std::lower_bound(map.buildings.begin(), map.buildings.end(), id,
                                     [](const Building& b, EntityId v) { return b.id < v; });
    if (at == map.buildings.end() || at->id != id) continue;  // the scenario reader reports these
    GasStation g{id, static_cast<std::size_t>(at - map.buildings.begin()), {}, false};
    for (std::size_t i = 0; i < map.buildings.size(); ++i) {
      const double dx = static_cast<double>(map.buildings[i].centroid.x) - at->centroid.x;
      const double dy = static_cast<double>(map.buildings[i].centroid.y) - at->centroid.y;
      if (std::hypot(dx, dy) <= range) g.reach.push_back(i);
    }
    gas_stations_.push_back(std::move(g));
  }
}

int IgnitionModel::poisson() {
  if (config_.random_lambda <= 0) return 0;
  int x = 0;
  double t = 0;
  while (true) {
    t -= std::log(poisson_random_.next_double()) / config_.random_lambda;
    if (t > 1.0) break;
    ++x;
  }
  return x;
}

std::vector<Ignition> IgnitionModel::next_cycle(const std::function<int(std::size_t)>& fieryness_of) {
  std::vector<Ignition> out;
  // IgnitionSimulator.processCommands: explosionGasStations first, then the random model.
  for (GasStation& g : gas_stations_) {
    if (g.exploded || fieryness_of(g.index) != 1) continue;
    g.exploded = true;
    for (const std::size_t i : g.reach) out.push_back({0, ids_[i], IgnitionCause::kGasStation, g.id});
  }
  const int n = poisson();
  for (int k = 0; k < n && next_ < order_.size(); ++k)
    out.push_back({0, ids_[order_[next_++]], IgnitionCause::kRandom, kNoEntity});
  return out;
}

std::vector<std::uint64_t> IgnitionModel::save() const {
  std::vector<std::uint64_t> words{poisson_random_.state(), next_, gas_stations_.size()};
  for (const GasStation& g : gas_stations_) words.push_back(g.exploded ? 1 : 0);
  return words;
}

void IgnitionModel::restore(const std::vector<std::uint64_t>& words) {
  if (words.size() != 3 + gas_stations_.size() || words[2] != gas_stations_.size() || words[1] > order_.size())
    throw InputError("checkpoint: the ignition state is for another map or scenario");
  for (std::size_t i = 0; i < gas_stations_.size(); ++i)
    if (words[3 + i] > 1) throw InputError("checkpoint: corrupt ignition state");
  poisson_random_.set_state(words[0]);
  next_ = static_cast<std::size_t>(words[1]);
  for (std::size_t i = 0; i < gas_stations_.size(); ++i) gas_stations_[i].exploded = words[3 + i] == 1;
}

}  // namespace fais::sim_fire
