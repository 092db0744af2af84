#pragma once
// The ResQ Freiburg fire model of the RoboCup Rescue server (rcrs-model.md 1.2-1.11), step for
// step: per building fuel, energy, lying water and material constants; scenario and run-time
// ignition; burning with a seeded burn-rate draw; water cooling twice per step; the 5 m air grid;
// radiation along precomputed view factors; fieryness 0-8; fire-brigade tanks, refills and the
// extinguish rules. Pure C++, no DDS: the firesim node and the standalone runner drive it.

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"
#include "fais/sim_fire/ignition.hpp"
#include "fais/sim_fire/view_factors.hpp"

namespace fais::sim_fire {

/// Per-material constants (keys resq-fire.{wooden,steel,concrete}_{energy,capacity,ignition}).
struct MaterialConstants {
  double energy_per_m3 = 0;    ///< fuel density: initial fuel = this x volume
  double capacity_per_m3 = 0;  ///< heat capacity: energy per degree = this x volume
  double ignition_c = 47;      ///< burns while T >= this (and fuel > 0)
};

/// Every constant of the fire model, read once from the map's resq-fire.cfg (rcrs-model.md
/// 1.11). Defaults are that file's values on kobe. A value of the wrong type or out of range
/// throws fais::InputError "<file>:<line>: <key>: <fault>".
struct FireConfig {
  /// Indexed by Material (wood, steel, concrete).
  std::array<MaterialConstants, 3> materials{{{2400.0, 1.1, 47.0}, {800.0, 1.0, 47.0}, {350.0, 1.5, 47.0}}};
  int cell_size_mm = 5000;                ///< resq-fire.cell_size: air grid cell edge
  double air_cell_heat_capacity = 0.004;  ///< resq-fire.air_cell_heat_capacity
  double air_to_air_flow = 1.0;           ///< resq-fire.air_to_air_flow
  double air_to_building_flow = 0.0015;   ///< resq-fire.air_to_building_flow
  double energy_loss = 0.86;              ///< resq-fire.energy_loss: air cells keep this share per step
  double radiation_coefficient = 0.011;   ///< resq-fire.radiation_coefficient
  double water_thermal_capacity = 20;     ///< resq-fire.water_thermal_capacity: energy per litre, burning
  double gamma = 0.2;                     ///< resq-fire.gamma: factor on it for buildings not burning
  double burn_rate_average = 0.15;        ///< resq-fire.burn-rate-average: mean of g
  double burn_rate_sd = 0.02;             ///< resq-fire.burn-rate-variance: used as the sd of g, as the server does
  int tank_maximum_l = 15000;             ///< resq-fire.water_capacity: refills stop here
  int initial_water_l = 15000;            ///< fire.tank.maximum: every tank starts full
  int refuge_refill_l = 1500;             ///< resq-fire.water_refill_rate, per cycle
  int hydrant_refill_l = 400;             ///< resq-fire.water_hydrant_refill_rate, per cycle
  int max_distance_mm = 50000;            ///< resq-fire.water_distance: brigade to building centroid
  int max_water_per_cycle_l = 3000;       ///< resq-fire.max_extinguish_power_sum, per brigade
  /// resq-fire.refuge_inflammable; the centres read resq-fire.fire_station_inflammable,
  /// police_office_inflammable and ambulance_center_inflammable (the server's names; the cfg files'
  /// firestation_/policeoffice_/ambulancecenter_ spellings are accepted when those are absent).
  bool refuge_inflammable = false;
  bool fire_station_inflammable = false;
  bool police_office_inflammable = false;
  bool ambulance_centre_inflammable = false;
  /// fais.fire.count-closing-wall. false (default, the server): the wall from the last apex back to
  /// the first is cast from but its area is not in totalWallArea, so it radiates nothing.
  bool count_closing_wall = false;
  /// fais.fire.independent-burn-rates. false (default, the server): every building replays the
  /// one java.util.Random(seed) Gaussian sequence, bit for bit, so the k-th burning step of every
  /// building has the same g. true (FAIS's switch): each building draws g from its own stream
  /// seeded from (seed, building id), so buildings burn independently.
  bool independent_burn_rates = false;
  /// The ignition simulator's keys (ignition.*, fais.fire.ignition): random ignitions and gas-station
  /// explosions, run by the model at the start of every step.
  IgnitionConfig ignition;

  /// Reads every key above; absent keys keep the defaults.
  static FireConfig from(const Config& config);
  /// The constants of a material (any code beyond concrete counts as concrete, as in the server).
  const MaterialConstants& material(Material m) const;
};

/// Fieryness as the server reports it (rcrs-model.md 1.10).
enum class Fieryness : std::uint8_t {
  kUnburnt = 0,
  kHeating = 1,
  kBurning = 2,
  kInferno = 3,
  kWaterDamage = 4,
  kMinorDamage = 5,
  kModerateDamage = 6,
  kSevereDamage = 7,
  kBurntOut = 8,
};
/// Fieryness 1-3: the only states that burn fuel and that water cools at the full rate.
inline bool on_fire(Fieryness f) { return f >= Fieryness::kHeating && f <= Fieryness::kInferno; }

// ---- The formulas, one function each, so they can be checked by hand ----------------------

/// Fieryness from the state (Building.getFieryness); a non-inflammable building is always 0.
/// At or above the ignition point the fuel share picks 1-3; with no fuel left it falls through to 8.
inline Fieryness fieryness_of(double temperature_c, double ignition_c, double fuel, double init_fuel,
                              bool was_ever_watered, bool inflammable) {
  if (!inflammable) return Fieryness::kUnburnt;
  if (temperature_c >= ignition_c) {
    if (fuel >= init_fuel * 0.66) return Fieryness::kHeating;
    if (fuel >= init_fuel * 0.33) return Fieryness::kBurning;
    if (fuel > 0) return Fieryness::kInferno;
  }
  if (fuel == init_fuel) return was_ever_watered ? Fieryness::kWaterDamage : Fieryness::kUnburnt;
  if (fuel >= init_fuel * 0.66) return Fieryness::kMinorDamage;
  if (fuel >= init_fuel * 0.33) return Fieryness::kModerateDamage;
  if (fuel > 0) return Fieryness::kSevereDamage;
  return Fieryness::kBurntOut;
}

/// Fuel burnt in one step at temperature T with draw g: init_fuel x max(0.005, T/1000 x
/// fuel/init_fuel x g), at most the fuel left (Building.getConsum).
inline double burn_amount(double temperature_c, double fuel, double init_fuel, double g) {
  if (fuel <= 0 || init_fuel <= 0) return 0;
  const double f = std::max(temperature_c / 1000.0 * (fuel / init_fuel) * g, 0.005);
  return std::min(init_fuel * f, fuel);
}

/// Building.getRadiationEnergy's constants: Stefan-Boltzmann, and the offset it adds to a
/// temperature to make it "kelvin" (293, the server's, not 273.15).
inline constexpr double kStefanBoltzmann = 5.6704e-8;
inline constexpr double kKelvinOffset = 293.0;

/// Radiation emitted in one step: (T+293)^4 x wall area x coefficient x Stefan-Boltzmann, at most
/// `energy` (Building.getRadiationEnergy).
inline double radiation_energy(double temperature_c, double wall_area_m2, double coefficient, double energy) {
  const double k = temperature_c + kKelvinOffset;
  return std::min(k * k * k * k * wall_area_m2 * coefficient * kStefanBoltzmann, energy);
}

/// One water-cooling pass (Simulator.waterCooling).
struct WaterCooling {
  double energy_removed = 0;
  int water_used_l = 0;
};
/// `energy_per_l` is water_thermal_capacity when on fire, x gamma otherwise. When the water could
/// remove more than `energy`, only the (truncated) share that removes all of it is used.
inline WaterCooling water_cooling(int water_l, double energy, double energy_per_l) {
  if (water_l <= 0 || energy <= 0) return {};
  const double effect = water_l * energy_per_l;
  if (effect <= energy) return {effect, water_l};
  return {energy, static_cast<int>(water_l * (energy / effect))};
}

// ---- State and reports -------------------------------------------------------------------

/// An air cell a building covers: grid indices and the share of a 10x10 lattice of the cell that
/// lies inside the building (0.01..1).
struct CellCover {
  std::uint32_t x = 0;
  std::uint32_t y = 0;
  double cover = 0;
};

/// One building of the model (Building.java). Temperature is energy / capacity in "degrees".
struct BuildingState {
  EntityId id = kNoEntity;
  Material material = Material::kWood;
  bool inflammable = true;
  bool refuge = false;
  Point centroid;                ///< mm, the point the extinguish distance is measured to
  double init_fuel = 0;          ///< energy_per_m3 x ground area x floors x 3 m
  double capacity = 0;           ///< capacity_per_m3 x ground area x floors x 3 m
  double ignition_c = 47;
  double total_wall_area_m2 = 0; ///< 3 m x wall length, closing wall per count_closing_wall
  std::vector<CellCover> cells;
  double fuel = 0;
  double energy = 0;
  int water_l = 0;               ///< water lying in the building, still to cool it
  bool was_ever_watered = false;
  double prev_burned = 0;        ///< fuel burnt in the last step
  /// energy / capacity; 0 for a building of no volume (which the model leaves inert).
  double temperature_c() const { return capacity > 0 ? energy / capacity : 0.0; }
  Fieryness fieryness() const {
    return fieryness_of(temperature_c(), ignition_c, fuel, init_fuel, was_ever_watered, inflammable);
  }
};

/// A fire brigade's tank and where it stands (the last position the node set).
struct BrigadeTank {
  EntityId id = kNoEntity;
  int water_l = 0;
  int water_used_l = 0;          ///< sprayed this cycle; reset after the extinguish phase
  EntityId location = kNoEntity; ///< area id
  Point position;                ///< mm
};

/// Why an extinguish request was accepted or rejected (ExtinguishRequest.validate, in its order,
/// with kNotABuilding checked right after the brigade).
enum class ExtinguishVerdict : std::uint8_t {
  kAccepted,
  kUnknownBrigade,
  kNotABuilding,
  kOverCycleSum,   ///< water used this cycle + request > max_water_per_cycle_l
  kTankShort,      ///< tank < request
  kOutOfRange,     ///< brigade to building centroid > max_distance_mm
  kNegativeWater,
};
inline constexpr std::size_t kExtinguishVerdicts = 7;
/// The reason in words ("out of range"), for records and logs.
const char* to_string(ExtinguishVerdict v);

/// One AKExtinguish the kernel accepted: `water_l` litres from `brigade` onto building `target`.
struct ExtinguishRequest {
  EntityId brigade = kNoEntity;
  EntityId target = kNoEntity;
  int water_l = 0;
};
/// A request and what became of it.
struct ExtinguishOutcome {
  ExtinguishRequest request;
  ExtinguishVerdict verdict = ExtinguishVerdict::kAccepted;
};

/// Where one building's energy went in a step. Balances: before + burnt + air + radiation_in -
/// water - radiation_out == after, to rounding.
struct BuildingEnergy {
  double before = 0;
  double burnt = 0;         ///< fuel turned into energy
  double water = 0;         ///< removed by water, both passes
  double air = 0;           ///< net from the air cells (negative when the building heats the air)
  double radiation_out = 0;
  double radiation_in = 0;
  double after = 0;
  double residual() const { return before + burnt + air + radiation_in - water - radiation_out - after; }
};
/// The step's energy account. Air cell energy is temperature x air_cell_heat_capacity x cell
/// size, so before + diffusion - sum(building air) == after for the grid too.
struct EnergyAccount {
  std::vector<BuildingEnergy> buildings;  ///< indexed like map.buildings
  double air_before = 0;
  double air_diffusion = 0;  ///< change by air-to-air flow and energy loss (<= 0)
  double air_after = 0;
  /// before + in - out - after summed over buildings and air; radiation lost to self hits and misses
  /// is an out.
  double total_residual() const;
};

/// What a building now shows the kernel: sent when its int temperature or fieryness changed.
struct BuildingChange {
  EntityId id = kNoEntity;
  Fieryness fieryness = Fieryness::kUnburnt;
  int temperature_c = 0;  ///< truncated, as the server's int property
  double fuel_share = 1;  ///< fuel / initial fuel
};
/// A tank whose water changed in the step.
struct BrigadeChange {
  EntityId id = kNoEntity;
  int water_l = 0;
};

/// The result of one step.
struct StepReport {
  int cycle = 0;
  std::vector<BuildingChange> buildings;  ///< ascending id
  std::vector<BrigadeChange> brigades;    ///< ascending id
  std::vector<ExtinguishOutcome> extinguish;  ///< in the order added
  /// Buildings that caught fire in this step and why: the ignition simulator's (random, gas station)
  /// first, then those the fire reached (spread), ascending id. The first step's report also lists
  /// the scenario's fires, with cycle 0.
  std::vector<Ignition> ignitions;
  EnergyAccount energy;
};

/// The fire model of one map. Owned and stepped by one thread (the firesim node's step thread or
/// the standalone runner); not thread-safe. Units: mm for positions, m^2 for areas, litres of
/// water, the server's energy units. Config: FireConfig (resq-fire.*, fire.tank.maximum,
/// fais.fire.*).
///
/// Where FAIS decides what the server leaves to chance or to Java: buildings are processed in
/// map.buildings order (ascending id; the server iterates a HashSet), which matters only for the
/// building-to-air exchange; state is double where the server mixes float and double; a
/// building of zero volume (ground area truncated to 0 m^2) is inert instead of producing NaN.
class FireModel {
public:
  /// Builds the state of every building, the air grid, one tank per fire brigade of the scenario
  /// (full, at its start area's centroid), and ignites the scenario's fires (every building, as
  /// World.igniteGISFires does). `view_factors` must have one entry per building (or none, for no
  /// radiation); else InputError. `seed` is random.seed (or the run's --seed).
  FireModel(const Map& map, const Scenario& scenario, const FireConfig& config, ViewFactors view_factors,
            std::uint64_t seed);
  /// The same on world.map and world.scenario.
  FireModel(const World& world, const FireConfig& config, ViewFactors view_factors, std::uint64_t seed);
  /// Copies the whole state, streams included, so a copy continues exactly like the original
  /// (what-if runs).
  FireModel(const FireModel& other);
  FireModel& operator=(const FireModel& other);
  FireModel(FireModel&&) noexcept;
  FireModel& operator=(FireModel&&) noexcept;
  ~FireModel();

  /// A run-time ignition (FireSimulatorWrapper.handleUpdate): sets T to 1.5 x ignition point if the
  /// building is inflammable and its fieryness is 0 or 4; returns whether it did.
  bool ignite(EntityId building);
  /// What-if runs from partial knowledge (the prediction's fire-model baseline): sets a
  /// building's temperature and the share of its fuel left, as someone believes them. Not part of
  /// any run of the server's model; false for an unknown or non-inflammable building.
  bool assume(EntityId building, double temperature_c, double fuel_share);
  /// Where a brigade stands before the next step (refills use it); false for an unknown brigade.
  bool set_brigade_position(EntityId brigade, EntityId area, Point position);
  /// Queues an extinguish request; it is validated and executed in the next step, in order.
  void add_extinguish(const ExtinguishRequest& request);
  /// Runs one cycle (rcrs-model.md 1.4): refill, extinguish, burn, cool, air grid, building-air
  /// exchange then radiation, cool. Before it, the ignition simulator (1.12), as the server's runs
  /// beside the fire simulator: it draws this cycle's IGNITIONs from the state the last step left,
  /// and the last cycle's IGNITIONs ignite now, so one reaches the fire a cycle after it is drawn,
  /// as the kernel's update delivers the ignition simulator's output to the fire simulator.
  StepReport step();
  /// The ignition simulator the model runs; nullptr when fais.fire.ignition is false.
  const IgnitionModel* ignition_model() const;
  /// Ignitions drawn in the last step that ignite (or fail to) at the start of the next.
  std::span<const Ignition> pending_ignitions() const;

  /// Replaces the burn-rate draw by a fixed g (tests and what-if runs); nullopt restores the draw.
  /// Not part of a checkpoint.
  void fix_burn_rate(std::optional<double> g);

  int cycle() const;  ///< steps run so far
  std::span<const BuildingState> buildings() const;  ///< indexed like map.buildings
  const BuildingState* building(EntityId id) const;  ///< nullptr if not a building
  std::optional<std::size_t> index_of(EntityId building) const;  ///< its index in buildings()
  std::span<const BrigadeTank> brigades() const;  ///< ascending id
  const BrigadeTank* brigade(EntityId id) const;  ///< nullptr if not a known brigade
  std::uint32_t air_width() const;   ///< cells along x
  std::uint32_t air_height() const;  ///< cells along y
  double air_temperature(std::uint32_t x, std::uint32_t y) const;  ///< 0 outside the grid
  /// Extinguish requests seen so far, by verdict (index = ExtinguishVerdict).
  const std::array<std::uint64_t, kExtinguishVerdicts>& verdict_counts() const;
  const FireConfig& config() const;  ///< the constants it runs with

  /// The whole mutable state (buildings, air cells, tanks, queued requests, burn-rate streams,
  /// what was last reported, counters) as bytes. Restoring it into a model built from the same
  /// map, config, view factors and seed continues exactly as the saved one would have.
  std::string save() const;
  /// Throws InputError "checkpoint: <fault>" for another map/config/seed, a truncated or corrupt
  /// byte string; the model is unchanged then.
  void restore(std::string_view bytes);
  void save_file(const std::filesystem::path& file) const;  ///< written atomically (temp + rename)
  void restore_file(const std::filesystem::path& file);    ///< InputError names the file

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- Standalone runs (no DDS) ------------------------------------------------------------

/// One cycle of a standalone run. burnt_area_ratio is the floor-area share of buildings that have
/// burnt (fieryness 1-3 or 5-8), the kernel's measure; damage_score is BuildingDamageScoreFunction
/// (rcrs-model.md 5: factors 1, 0.66, 0.33, 0, 0.9, 0.75, 0.5, 0.25, 0 weighted by floor area x
/// importance).
struct CycleRow {
  int cycle = 0;
  std::uint32_t burning = 0;    ///< fieryness 1-3
  std::uint32_t burnt_out = 0;  ///< fieryness 8
  double burnt_area_ratio = 0;
  double damage_score = 1;
  /// Buildings that caught fire in this cycle, by IgnitionCause (the scenario's count at cycle 1).
  std::array<std::uint32_t, kIgnitionCauses> ignitions{};
};

/// The row of the model's current state (cycle = model.cycle()).
CycleRow summarise(const FireModel& model, const Map& map);

/// Runs the model from the scenario's fires with no brigades for `cycles` steps and returns one row
/// per cycle 1..cycles. The caller supplies the view factors (load_or_compute).
std::vector<CycleRow> run_standalone(const World& world, const Config& config, std::uint64_t seed, int cycles,
                                     ViewFactors view_factors);

/// CSV with header "cycle,burning,burnt_out,burnt_area_ratio,damage_score,ignited_scenario,ignited_random,
/// ignited_gas_station,ignited_spread".
void write_csv(std::ostream& out, std::span<const CycleRow> rows);
void write_csv(const std::filesystem::path& file, std::span<const CycleRow> rows);

}  // namespace fais::sim_fire
