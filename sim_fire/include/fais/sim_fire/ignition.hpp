#pragma once
// The server's ignition simulator (rcrs-model.md 1.12, modules/ignition): new fires the scenario
// did not start. DDS-free; the fire model owns one and runs it at the start of every step
// (fire_model.hpp says why it is not a process of its own).
//   - Random ignition (RandomIgnitionModel): every building, special ones included, shuffled once
//     by java.util.Random(seed) (Collections.shuffle); each cycle n ~ Poisson(lambda) from a second
//     java.util.Random(seed) (uncommons-maths' PoissonGenerator), and the next n buildings in that
//     order get IGNITION, whatever they are by then.
//   - Gas stations (IgnitionSimulator.explosionGasStations): a gas station that shows fieryness 1
//     explodes, once: every building within ignition.gas_station.explosion.range of it gets
//     IGNITION.
// IGNITION ignites a building only if it is inflammable and at fieryness 0 or 4 (rcrs-model.md
// 1.3, FireModel::ignite). Where FAIS decides what the server leaves to Java: buildings are taken
// in ascending id order before the shuffle (the server iterates its world model's hash map), and
// "within range" is centroid to centroid, at most the range (StandardWorldModel's grid index).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"
#include "fais/sim_fire/java_random.hpp"

namespace fais::sim_fire {

struct IgnitionConfig {
  double random_lambda = 0;       ///< ignition.random.lambda: mean random ignitions per cycle
  int gas_station_range_mm = 0;   ///< ignition.gas_station.explosion.range
  /// fais.fire.ignition: false leaves only the scenario's fires and their spread (the fire
  /// simulator without the server's ignition simulator, as in rcrs-model.md 9's headless checks).
  bool enabled = true;

  /// Reads the keys above; a wrong type or a negative value throws InputError naming the key.
  static IgnitionConfig from(const Config& config);
};

/// Why a building caught fire (the record's `ignition.cause`).
enum class IgnitionCause : std::uint8_t { kScenario, kRandom, kGasStation, kSpread };
/// "scenario", "random", "gas_station", "spread".
const char* to_string(IgnitionCause cause);
inline constexpr std::size_t kIgnitionCauses = 4;

/// A building set alight, why, and for a gas station's explosion which one.
struct Ignition {
  int cycle = 0;  ///< the step in which the building caught fire (0: the scenario's)
  EntityId building = kNoEntity;
  IgnitionCause cause = IgnitionCause::kRandom;
  EntityId source = kNoEntity;  ///< the gas station that exploded; kNoEntity otherwise
  friend bool operator==(const Ignition&, const Ignition&) = default;
};

class IgnitionModel {
public:
  /// `seed`: random.seed (or the run's --seed), as the fire model's.
  IgnitionModel(const Map& map, const Scenario& scenario, IgnitionConfig config, std::uint64_t seed);

  /// One cycle of the ignition simulator (processCommands): first the gas stations not yet exploded
  /// whose fieryness is 1 (`fieryness_of(i)` for map.buildings[i] as the cycle began), in id order,
  /// each building within range once per explosion; then the random draw. Each entry is one
  /// IGNITION set; whether it ignites is the fire model's rule.
  std::vector<Ignition> next_cycle(const std::function<int(std::size_t)>& fieryness_of);

  /// The buildings in the order random ignitions take them (map.buildings indices).
  const std::vector<std::size_t>& order() const { return order_; }
  /// How many of `order()` random ignitions have taken so far.
  std::size_t taken() const { return next_; }
  const IgnitionConfig& config() const { return config_; }

  /// The mutable state as words: the Poisson stream, the position in the order, which gas stations
  /// have exploded. A model built from the same map, scenario, config and seed continues exactly.
  std::vector<std::uint64_t> save() const;
  /// InputError "checkpoint: ..." for words of another model; the model is unchanged then.
  void restore(const std::vector<std::uint64_t>& words);

private:
  struct GasStation {
    EntityId id = kNoEntity;
    std::size_t index = 0;            ///< in map.buildings
    std::vector<std::size_t> reach;   ///< buildings within range, map order
    bool exploded = false;
  };
  /// uncommons-maths PoissonGenerator.nextValue: count exponential inter-arrival times (of mean
  /// 1/lambda) until their sum passes 1.
  int poisson();

  IgnitionConfig config_;
  std::vector<std::size_t> order_;
  std::vector<EntityId> ids_;  ///< map.buildings' ids, by index
  std::size_t next_ = 0;
  JavaRandom poisson_random_;
  std::vector<GasStation> gas_stations_;  ///< by id
};

}  // namespace fais::sim_fire
