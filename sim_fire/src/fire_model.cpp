// The ResQ Freiburg fire model (rcrs-model.md 1): state, the step, tanks and checkpoints.
// FireConfig parsing, checkpoint files and the standalone runner are in fire_standalone.cpp. Section numbers below
// refer to rcrs-model.md.

#include "fais/sim_fire/fire_model.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "checkpoint_io.hpp"
#include "fais/sim_fire/java_random.hpp"
#include "fais/core/error.hpp"

namespace fais::sim_fire {

using checkpoint_io::fnv1a;
using checkpoint_io::Reader;
using checkpoint_io::word_checksum;
using checkpoint_io::Writer;

namespace {

constexpr double kFloorHeightM = 3.0;       // Building.FLOOR_HEIGHT
constexpr double kIgnitionFactor = 1.5;     // ignite(): T = 1.5 x ignition point
constexpr int kLattice = 10;  // Geometry.percent: 10 x 10 points per cell

std::uint64_t mix64(std::uint64_t z) {  // SplitMix64's finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A burn-rate stream: either java.util.Random (48-bit LCG, nextGaussian's polar method with its
// cached second value), to replay the server's draws, or a SplitMix64 stream per building. Both
// have a few bytes of state, so checkpoints stay small.
struct BurnStream {
  std::uint64_t state = 0;
  double cached = 0;
  bool has_cached = false;
};
BurnStream java_stream(std::uint64_t seed) { return {JavaRandom(static_cast<std::int64_t>(seed)).state(), 0, false}; }
BurnStream fais_stream(std::uint64_t seed, EntityId id) {
  return {mix64(seed ^ mix64(0x6A09E667F3BCC909ull + static_cast<std::uint32_t>(id))), 0, false};
}

double uniform(BurnStream& s, bool java) {
  if (java) {
    JavaRandom r;
    r.set_state(s.state);
    const double u = r.next_double();
    s.state = r.state();
    return u;
  }
  s.state += 0x9E3779B97F4A7C15ull;
  return static_cast<double>(mix64(s.state) >> 11) * 0x1.0p-53;
}

double gaussian(BurnStream& s, bool java) {
  if (s.has_cached) {
    s.has_cached = false;
    return s.cached;
  }
  double v1 = 0, v2 = 0, q = 0;
  do {
    v1 = 2 * uniform(s, java) - 1;
    v2 = 2 * uniform(s, java) - 1;
    q = v1 * v1 + v2 * v2;
  } while (q >= 1 || q == 0);
  const double m = std::sqrt(-2 * std::log(q) / q);
  s.cached = v2 * m;
  s.has_cached = true;
  return v1 * m;
}

// Where the horizontal line at y crosses the polygon's edges, sorted. A point (x, y) is inside when
// an odd number of them lie right of x: even-odd with half-open edges, which agrees with
// java.awt.Polygon.contains on boundary points (inside when the space just right of, or just
// above, the point is inside).
void crossings(std::span<const Point> poly, double y, std::vector<double>& xs) {
  xs.clear();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double xi = poly[i].x, yi = poly[i].y, xj = poly[j].x, yj = poly[j].y;
    if ((yi <= y) != (yj <= y)) xs.push_back(xi + (y - yi) * (xj - xi) / (yj - yi));
  }
  std::sort(xs.begin(), xs.end());
}

double wall_area_m2(const Building& b, bool count_closing_wall) {
  double length_mm = 0;
  const std::size_t n = b.apexes.size();
  for (std::size_t i = 0; i + 1 < n; ++i) length_mm += distance_mm(b.apexes[i], b.apexes[i + 1]);
  if (count_closing_wall && n > 1) length_mm += distance_mm(b.apexes[n - 1], b.apexes[0]);
  return kFloorHeightM * length_mm / 1000.0;
}

bool inflammable(const Building& b, const FireConfig& c) {
  switch (b.use) {
    case BuildingUse::kRefuge: return c.refuge_inflammable;
    case BuildingUse::kFireStation: return c.fire_station_inflammable;
    case BuildingUse::kPoliceOffice: return c.police_office_inflammable;
    case BuildingUse::kAmbulanceCentre: return c.ambulance_centre_inflammable;
    default: return true;
  }
}

constexpr std::string_view kMagic = "FAISFIRE";
constexpr std::uint64_t kVersion = 3;  // 2: word_checksum; 3: the ignition simulator

}  // namespace

// ---- The model ---------------------------------------------------------------------------

struct FireModel::Impl {
  FireConfig config;
  ViewFactors view;
  std::uint64_t seed = 0;
  std::uint64_t fingerprint = 0;
  std::vector<BuildingState> buildings;
  std::unordered_map<EntityId, std::size_t> index;
  std::unordered_set<EntityId> hydrants;
  std::vector<BrigadeTank> brigades;
  std::vector<BurnStream> streams;
  std::uint32_t nx = 0, ny = 0, stride = 0;  // air grid, stored with a border of zero cells
  std::vector<double> air, air_next;
  std::vector<int> reported_temp;
  std::vector<Fieryness> reported_fieryness;
  std::vector<int> reported_water;
  std::vector<ExtinguishRequest> pending;
  std::array<std::uint64_t, kExtinguishVerdicts> counts{};
  int cycle = 0;
  std::optional<double> fixed_g;
  std::optional<IgnitionModel> ignition;    // absent when fais.fire.ignition is false
  std::vector<Ignition> ignition_queue;     // drawn last step, ignite at the start of the next
  std::vector<EntityId> scenario_fires;     // reported in the first step's report
  std::vector<char> was_on_fire;            // per building, at the start of the running step

  std::size_t cell(std::uint32_t x, std::uint32_t y) const { return (y + 1) * stride + (x + 1); }
  double cell_energy_factor() const { return config.air_cell_heat_capacity * config.cell_size_mm; }
  BrigadeTank* tank(EntityId id) {
    auto it = std::lower_bound(brigades.begin(), brigades.end(), id, [](auto& b, EntityId v) { return b.id < v; });
    return it != brigades.end() && it->id == id ? &*it : nullptr;
  }
  double air_energy() const {
    double sum = 0;
    for (const double t : air) sum += t;
    return sum * cell_energy_factor();
  }
  void init_air(const Map& map);
  void refill();
  void extinguish(StepReport& report);
  void burn(EnergyAccount& account);
  void cool(EnergyAccount& account);
  void diffuse();
  void exchange(EnergyAccount& account);
  void report_changes(StepReport& report);
  bool ignite(BuildingState& b) const;
  void ignite_step(StepReport& report);
  void report_spread(StepReport& report);
};

// 1.3, FireModel::ignite: only an inflammable building, unburnt or water-damaged, takes fire.
bool FireModel::Impl::ignite(BuildingState& b) const {
  const Fieryness f = b.fieryness();
  if (!b.inflammable || (f != Fieryness::kUnburnt && f != Fieryness::kWaterDamage)) return false;
  b.energy = b.capacity * b.ignition_c * kIgnitionFactor;
  return true;
}

// 1.12: the ignition simulator of this cycle sees the state the last step left; what it drew
// last cycle reaches the fire now (FireSimulatorWrapper.handleUpdate before the step).
void FireModel::Impl::ignite_step(StepReport& report) {
  if (cycle == 1)
    for (const EntityId id : scenario_fires) report.ignitions.push_back({0, id, IgnitionCause::kScenario, kNoEntity});
  std::vector<Ignition> drawn;
  if (ignition)
    drawn = ignition->next_cycle([this](std::size_t i) { return static_cast<int>(buildings[i].fieryness()); });
  for (Ignition& g : ignition_queue) {
    const auto it = index.find(g.building);
    if (it == index.end() || !ignite(buildings[it->second])) continue;
    g.cycle = cycle;
    report.ignitions.push_back(g);
  }
  ignition_queue = std::move(drawn);
  was_on_fire.resize(buildings.size());
  for (std::size_t i = 0; i < buildings.size(); ++i) was_on_fire[i] = on_fire(buildings[i].fieryness());
}

// A building that was not on fire as the step began and is now: the fire reached it.
void FireModel::Impl::report_spread(StepReport& report) {
  for (std::size_t i = 0; i < buildings.size(); ++i)
    if (!was_on_fire[i] && on_fire(buildings[i].fieryness()))
      report.ignitions.push_back({cycle, buildings[i].id, IgnitionCause::kSpread, kNoEntity});
}

void FireModel::Impl::init_air(const Map& map) {
  // 1.7: the grid spans the bounding box of all building apexes, 1 + extent / cell cells per axis.
  std::int64_t min_x = std::numeric_limits<std::int32_t>::max(), min_y = min_x, max_x = 0, max_y = 0;
  for (const Building& b : map.buildings)
    for (const Point p : b.apexes) {
      min_x = std::min<std::int64_t>(min_x, p.x), max_x = std::max<std::int64_t>(max_x, p.x);
      min_y = std::min<std::int64_t>(min_y, p.y), max_y = std::max<std::int64_t>(max_y, p.y);
    }
  if (min_x > max_x) min_x = max_x = min_y = max_y = 0;
  const std::int64_t size = config.cell_size_mm;
  nx = static_cast<std::uint32_t>(1 + (max_x - min_x) / size);
  ny = static_cast<std::uint32_t>(1 + (max_y - min_y) / size);
  stride = nx + 2;
  air.assign(static_cast<std::size_t>(stride) * (ny + 2), 0.0);
  air_next = air;
  const double step = static_cast<double>(size) / kLattice;
  std::vector<double> xs;
  for (std::size_t i = 0; i < map.buildings.size(); ++i) {
    const auto& poly = map.buildings[i].apexes;
    if (poly.size() < 3) continue;
    std::int64_t bx0 = poly[0].x, bx1 = bx0, by0 = poly[0].y, by1 = by0;
    for (const Point p : poly)
      bx0 = std::min<std::int64_t>(bx0, p.x), bx1 = std::max<std::int64_t>(bx1, p.x),
      by0 = std::min<std::int64_t>(by0, p.y), by1 = std::max<std::int64_t>(by1, p.y);
    // Geometry.percent: count the points of a 10 x 10 lattice per cell inside the polygon, one
    // lattice row at a time against that row's edge crossings.
    const std::int64_t cx0 = (bx0 - min_x) / size, cx1 = (bx1 - min_x) / size;
    std::vector<int> pc(static_cast<std::size_t>(cx1 - cx0 + 1));
    for (std::int64_t cy = (by0 - min_y) / size; cy <= (by1 - min_y) / size; ++cy) {
      std::fill(pc.begin(), pc.end(), 0);
      for (int b = 0; b < kLattice; ++b) {
        crossings(poly, static_cast<double>(cy * size + min_y) + step * b, xs);
        for (std::int64_t cx = cx0; cx <= cx1; ++cx)
          for (int a = 0; a < kLattice; ++a) {
            const double x = static_cast<double>(cx * size + min_x) + step * a;
            pc[static_cast<std::size_t>(cx - cx0)] += (xs.end() - std::upper_bound(xs.begin(), xs.end(), x)) & 1;
          }
      }
      for (std::int64_t cx = cx0; cx <= cx1; ++cx)
        if (const int n = pc[static_cast<std::size_t>(cx - cx0)]; n > 0)
          buildings[i].cells.push_back({static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cy), n / 100.0});
    }
  }
}

void FireModel::Impl::refill() {
  // 1.9: a hydrant fills only its lowest-id brigade (brigades are in ascending id order), else a
  // refuge that is not burning badly fills whoever stands in it.
  std::unordered_set<EntityId> hydrant_taken;
  for (BrigadeTank& t : brigades) {
    if (t.location == kNoEntity) continue;
    int add = 0;
    if (hydrants.count(t.location)) {
      if (hydrant_taken.insert(t.location).second) add = config.hydrant_refill_l;
    } else if (auto it = index.find(t.location); it != index.end() && buildings[it->second].refuge) {
      const Fieryness f = buildings[it->second].fieryness();
      if (f != Fieryness::kInferno && f != Fieryness::kModerateDamage && f != Fieryness::kSevereDamage)
        add = config.refuge_refill_l;
    }
    if (add > 0)
      t.water_l = static_cast<int>(std::min<std::int64_t>(config.tank_maximum_l, std::int64_t{t.water_l} + add));
  }
}

void FireModel::Impl::extinguish(StepReport& report) {
  for (const ExtinguishRequest& r : pending) {
    BrigadeTank* t = tank(r.brigade);
    const auto target = index.find(r.target);
    ExtinguishVerdict v = ExtinguishVerdict::kAccepted;
    if (!t) v = ExtinguishVerdict::kUnknownBrigade;
    else if (target == index.end()) v = ExtinguishVerdict::kNotABuilding;
    else if (std::int64_t{t->water_used_l} + r.water_l > config.max_water_per_cycle_l)
      v = ExtinguishVerdict::kOverCycleSum;
    else if (t->water_l < r.water_l) v = ExtinguishVerdict::kTankShort;
    else if (distance_mm(t->position, buildings[target->second].centroid) > config.max_distance_mm)
      v = ExtinguishVerdict::kOutOfRange;
    else if (r.water_l < 0) v = ExtinguishVerdict::kNegativeWater;
    ++counts[static_cast<std::size_t>(v)];
    report.extinguish.push_back({r, v});
    if (v != ExtinguishVerdict::kAccepted) continue;
    BuildingState& b = buildings[target->second];
    t->water_l -= r.water_l;
    t->water_used_l += r.water_l;
    b.water_l += r.water_l;
    if (r.water_l > 0) b.was_ever_watered = true;
  }
  pending.clear();
  for (BrigadeTank& t : brigades) t.water_used_l = 0;
}

void FireModel::Impl::burn(EnergyAccount& account) {
  const bool java = !config.independent_burn_rates;
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    BuildingState& b = buildings[i];
    b.prev_burned = 0;
    if (b.capacity <= 0 || !b.inflammable || b.fuel <= 0 || b.temperature_c() < b.ignition_c) continue;
    // 1.5: g ~ N(average, sd); the server's GaussianGenerator draws once per burning step.
    const double g = fixed_g ? *fixed_g : gaussian(streams[i], java) * config.burn_rate_sd + config.burn_rate_average;
    const double consumed = burn_amount(b.temperature_c(), b.fuel, b.init_fuel, g);
    b.energy += consumed;
    b.fuel -= consumed;
    b.prev_burned = consumed;
    account.buildings[i].burnt += consumed;
  }
}

void FireModel::Impl::cool(EnergyAccount& account) {
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    BuildingState& b = buildings[i];
    if (b.water_l <= 0) continue;
    // 1.6: the coefficient depends on the fieryness at this moment.
    const double per_l = on_fire(b.fieryness()) ? config.water_thermal_capacity
                                                : config.water_thermal_capacity * config.gamma;
    const WaterCooling w = water_cooling(b.water_l, b.energy, per_l);
    b.water_l -= w.water_used_l;
    b.energy -= w.energy_removed;
    account.buildings[i].water += w.energy_removed;
  }
}

void FireModel::Impl::diffuse() {
  // 1.7: each cell moves towards the mean of its 8 neighbours (outside the grid counts as 0),
  // then keeps energy_loss of the result. Computed on a copy.
  const double flow = config.air_to_air_flow, loss = config.energy_loss;
  for (std::uint32_t y = 0; y < ny; ++y) {
    const std::size_t left = cell(0, y) - 1;  // the border cell left of column 0
    const double* up = &air[left - stride];
    const double* mid = &air[left];
    const double* down = &air[left + stride];
    double* out = &air_next[left + 1];
    for (std::uint32_t x = 0; x < nx; ++x) {
      const double sum = up[x] + up[x + 1] + up[x + 2] + mid[x] + mid[x + 2] + down[x] + down[x + 1] + down[x + 2];
      const double t = mid[x + 1];
      out[x] = std::max(0.0, (t + (sum / 8.0 - t) * flow) * loss);
    }
  }
  air.swap(air_next);
}

void FireModel::Impl::exchange(EnergyAccount& account) {
  // 1.8, first half: building by building, so later buildings see the cells earlier ones changed.
  const double size = config.cell_size_mm, to_building = config.air_to_building_flow * size;
  const double per_cell = 1.0 / (config.air_cell_heat_capacity * size);
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    BuildingState& b = buildings[i];
    if (b.capacity <= 0 || b.cells.empty()) continue;
    const double t = b.temperature_c();
    double delta = 0;
    for (const CellCover& c : b.cells) {
      double& cell_t = air[cell(c.x, c.y)];
      const double e = (cell_t - t) * to_building * c.cover;
      delta += e;
      cell_t -= e * per_cell;
    }
    b.energy += delta;
    account.buildings[i].air += delta;
  }
  // Second half: radiation from a snapshot of every building's emission, shared by view factor;
  // what no other building receives (self hits, misses) is lost.
  std::vector<double> emitted(buildings.size(), 0.0);
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const BuildingState& b = buildings[i];
    if (b.capacity > 0)
      emitted[i] = std::max(0.0, radiation_energy(b.temperature_c(), b.total_wall_area_m2,
                                                  config.radiation_coefficient, b.energy));
  }
  for (std::size_t i = 0; i < buildings.size() && !view.targets.empty(); ++i) {
    if (emitted[i] <= 0) continue;
    for (const ViewFactors::Target& to : view.targets[i]) {
      const double e = emitted[i] * to.fraction;
      buildings[to.building].energy += e;
      account.buildings[to.building].radiation_in += e;
    }
  }
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    buildings[i].energy -= emitted[i];
    account.buildings[i].radiation_out += emitted[i];
  }
}

void FireModel::Impl::report_changes(StepReport& report) {
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const BuildingState& b = buildings[i];
    const Fieryness f = b.fieryness();
    const double t = std::clamp(b.temperature_c(), -2e9, 2e9);
    const int temp = static_cast<int>(t);  // truncated like the server's (int) property
    if (temp == reported_temp[i] && f == reported_fieryness[i]) continue;
    reported_temp[i] = temp;
    reported_fieryness[i] = f;
    report.buildings.push_back({b.id, f, temp, b.init_fuel > 0 ? b.fuel / b.init_fuel : 1.0});
  }
  for (std::size_t i = 0; i < brigades.size(); ++i) {
    if (brigades[i].water_l == reported_water[i]) continue;
    reported_water[i] = brigades[i].water_l;
    report.brigades.push_back({brigades[i].id, brigades[i].water_l});
  }
}

FireModel::FireModel(const Map& map, const Scenario& scenario, const FireConfig& config, ViewFactors view_factors,
                     std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.config = config;
  m.seed = seed;
  const std::size_t n = map.buildings.size();
  if (!view_factors.targets.empty() && view_factors.targets.size() != n)
    throw InputError("view factors: " + std::to_string(view_factors.targets.size()) + " sources for " +
                     std::to_string(n) + " buildings");
  for (const auto& targets : view_factors.targets)
    for (const auto& t : targets)
      if (t.building >= n || !(t.fraction >= 0 && t.fraction <= 1))
        throw InputError("view factors: a target is not a building or its fraction is not in [0, 1]");
  m.view = std::move(view_factors);
  m.buildings.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Building& src = map.buildings[i];
    const MaterialConstants& k = config.material(src.material);
    // 1.2: volume = ground area (int m^2) x floors x 3 m.
    const double volume = static_cast<double>(src.ground_area_m2) * src.floors * kFloorHeightM;
    m.buildings.push_back({.id = src.id, .material = src.material, .inflammable = inflammable(src, config),
                           .refuge = src.use == BuildingUse::kRefuge, .centroid = src.centroid,
                           .init_fuel = k.energy_per_m3 * volume, .capacity = k.capacity_per_m3 * volume,
                           .ignition_c = k.ignition_c,
                           .total_wall_area_m2 = wall_area_m2(src, config.count_closing_wall), .cells = {},
                           .fuel = k.energy_per_m3 * volume});
    m.index.emplace(src.id, i);
    m.streams.push_back(config.independent_burn_rates ? fais_stream(seed, src.id) : java_stream(seed));
  }
  m.init_air(map);
  for (const Road& r : map.roads)
    if (r.hydrant) m.hydrants.insert(r.id);
  m.hydrants.insert(scenario.hydrants.begin(), scenario.hydrants.end());
  for (const AgentStart& a : scenario.agents) {
    if (a.kind != AgentKind::kFireBrigade) continue;
    const Area* at = map.area(a.location);
    m.brigades.push_back({a.id, config.initial_water_l, 0, a.location, at ? at->centroid : Point{}});
  }
  std::stable_sort(m.brigades.begin(), m.brigades.end(), [](auto& a, auto& b) { return a.id < b.id; });
  m.brigades.erase(std::unique(m.brigades.begin(), m.brigades.end(), [](auto& a, auto& b) { return a.id == b.id; }),
                   m.brigades.end());
  for (const EntityId id : scenario.fires)  // 1.3: World.igniteGISFires ignites whatever is marked
    if (auto it = m.index.find(id); it != m.index.end()) {
      BuildingState& b = m.buildings[it->second];
      b.energy = b.capacity * b.ignition_c * kIgnitionFactor;
      m.scenario_fires.push_back(id);
    }
  std::sort(m.scenario_fires.begin(), m.scenario_fires.end());
  m.scenario_fires.erase(std::unique(m.scenario_fires.begin(), m.scenario_fires.end()), m.scenario_fires.end());
  if (config.ignition.enabled) m.ignition.emplace(map, scenario, config.ignition, seed);
  m.reported_temp.assign(n, 0);
  m.reported_fieryness.assign(n, Fieryness::kUnburnt);
  for (const BrigadeTank& t : m.brigades) m.reported_water.push_back(t.water_l);
  // What a checkpoint must match: the static state built above and the constants of the step.
  Writer w;
  w.word(seed), w.word(!config.independent_burn_rates), w.word(m.nx), w.word(m.ny), w.word(n);
  for (const double v : {config.air_cell_heat_capacity, config.air_to_air_flow, config.air_to_building_flow,
                         config.energy_loss, config.radiation_coefficient, config.water_thermal_capacity,
                         config.gamma, config.burn_rate_average, config.burn_rate_sd})
    w.io(v);
  for (const BuildingState& b : m.buildings)
    w.io(b.id), w.io(b.init_fuel), w.io(b.capacity), w.io(b.total_wall_area_m2), w.word(b.cells.size());
  for (const BrigadeTank& t : m.brigades) w.io(t.id);
  w.word(config.ignition.enabled), w.io(config.ignition.random_lambda), w.io(config.ignition.gas_station_range_mm);
  m.fingerprint = fnv1a(w.out);
}

FireModel::FireModel(const World& world, const FireConfig& config, ViewFactors view_factors, std::uint64_t seed)
    : FireModel(world.map, world.scenario, config, std::move(view_factors), seed) {}
FireModel::FireModel(const FireModel& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
FireModel& FireModel::operator=(const FireModel& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
FireModel::FireModel(FireModel&&) noexcept = default;
FireModel& FireModel::operator=(FireModel&&) noexcept = default;
FireModel::~FireModel() = default;

bool FireModel::ignite(EntityId id) {
  const auto it = impl_->index.find(id);
  return it != impl_->index.end() && impl_->ignite(impl_->buildings[it->second]);
}

bool FireModel::assume(EntityId id, double temperature_c, double fuel_share) {
  const auto it = impl_->index.find(id);
  if (it == impl_->index.end()) return false;
  BuildingState& b = impl_->buildings[it->second];
  if (!b.inflammable) return false;
  b.energy = b.capacity * std::max(0.0, temperature_c);
  b.fuel = b.init_fuel * std::clamp(fuel_share, 0.0, 1.0);
  return true;
}

bool FireModel::set_brigade_position(EntityId brigade, EntityId area, Point position) {
  BrigadeTank* t = impl_->tank(brigade);
  if (!t) return false;
  t->location = area;
  t->position = position;
  return true;
}

void FireModel::add_extinguish(const ExtinguishRequest& request) { impl_->pending.push_back(request); }

StepReport FireModel::step() {
  Impl& m = *impl_;
  StepReport report;
  report.cycle = ++m.cycle;
  EnergyAccount& account = report.energy;
  account.buildings.resize(m.buildings.size());
  for (std::size_t i = 0; i < m.buildings.size(); ++i) account.buildings[i].before = m.buildings[i].energy;
  account.air_before = m.air_energy();
  m.ignite_step(report);
  m.refill();
  m.extinguish(report);
  m.burn(account);
  m.cool(account);
  m.diffuse();
  account.air_diffusion = m.air_energy() - account.air_before;
  m.exchange(account);
  m.cool(account);
  account.air_after = m.air_energy();
  for (std::size_t i = 0; i < m.buildings.size(); ++i) account.buildings[i].after = m.buildings[i].energy;
  m.report_changes(report);
  m.report_spread(report);
  return report;
}

const IgnitionModel* FireModel::ignition_model() const { return impl_->ignition ? &*impl_->ignition : nullptr; }
std::span<const Ignition> FireModel::pending_ignitions() const { return impl_->ignition_queue; }

void FireModel::fix_burn_rate(std::optional<double> g) { impl_->fixed_g = g; }
int FireModel::cycle() const { return impl_->cycle; }
std::span<const BuildingState> FireModel::buildings() const { return impl_->buildings; }
std::optional<std::size_t> FireModel::index_of(EntityId id) const {
  const auto it = impl_->index.find(id);
  return it == impl_->index.end() ? std::nullopt : std::optional<std::size_t>(it->second);
}
const BuildingState* FireModel::building(EntityId id) const {
  const auto i = index_of(id);
  return i ? &impl_->buildings[*i] : nullptr;
}
std::span<const BrigadeTank> FireModel::brigades() const { return impl_->brigades; }
const BrigadeTank* FireModel::brigade(EntityId id) const { return impl_->tank(id); }
std::uint32_t FireModel::air_width() const { return impl_->nx; }
std::uint32_t FireModel::air_height() const { return impl_->ny; }
double FireModel::air_temperature(std::uint32_t x, std::uint32_t y) const {
  return x < impl_->nx && y < impl_->ny ? impl_->air[impl_->cell(x, y)] : 0.0;
}
const std::array<std::uint64_t, kExtinguishVerdicts>& FireModel::verdict_counts() const { return impl_->counts; }
const FireConfig& FireModel::config() const { return impl_->config; }

// ---- Checkpoints -------------------------------------------------------------------------

namespace {
// The mutable state, in checkpoint order. M is Impl or const Impl, A a Writer or a Reader.
template <typename A, typename M>
void transfer(A& a, M& m) {
  a.io(m.cycle);
  a.count(m.buildings.size(), "buildings");
  for (std::size_t i = 0; i < m.buildings.size(); ++i) {
    auto& b = m.buildings[i];
    auto& s = m.streams[i];
    a.io(b.fuel), a.io(b.energy), a.io(b.water_l), a.io(b.was_ever_watered), a.io(b.prev_burned);
    a.io(m.reported_temp[i]), a.io(m.reported_fieryness[i]), a.io(s.state), a.io(s.cached), a.io(s.has_cached);
  }
  a.count(m.air.size(), "air cells");
  for (auto& t : m.air) a.io(t);
  a.count(m.brigades.size(), "brigades");
  for (std::size_t i = 0; i < m.brigades.size(); ++i) {
    auto& t = m.brigades[i];
    a.io(t.water_l), a.io(t.water_used_l), a.io(t.location), a.io(t.position.x), a.io(t.position.y);
    a.io(m.reported_water[i]);
  }
  a.resize(m.pending);
  for (auto& q : m.pending) a.io(q.brigade), a.io(q.target), a.io(q.water_l);
  for (auto& c : m.counts) a.io(c);
}
}  // namespace

std::string FireModel::save() const {
  Writer w;
  w.out.append(kMagic);
  w.word(kVersion), w.word(impl_->fingerprint);
  transfer(w, std::as_const(*impl_));
  const std::vector<std::uint64_t> words = impl_->ignition ? impl_->ignition->save() : std::vector<std::uint64_t>{};
  w.word(words.size());
  for (const std::uint64_t v : words) w.word(v);
  w.word(impl_->ignition_queue.size());
  for (const Ignition& g : impl_->ignition_queue)
    w.io(g.building), w.word(static_cast<std::uint64_t>(g.cause)), w.io(g.source);
  w.word(word_checksum(w.out));
  return std::move(w.out);
}

void FireModel::restore(std::string_view bytes) {
  if (bytes.size() < kMagic.size() + 8 || bytes.substr(0, kMagic.size()) != kMagic)
    throw InputError("checkpoint: not a FAIS fire checkpoint");
  Reader tail{bytes.substr(bytes.size() - 8)};
  if (tail.word() != word_checksum(bytes.substr(0, bytes.size() - 8))) throw InputError("checkpoint: checksum mismatch");
  Reader r{bytes.substr(0, bytes.size() - 8), kMagic.size()};
  if (r.word() != kVersion) throw InputError("checkpoint: unknown version");
  if (r.word() != impl_->fingerprint) throw InputError("checkpoint: made for another map, config or seed");
  Impl m = *impl_;  // parse into a copy, so a bad checkpoint leaves the model as it was
  transfer(r, m);
  const std::uint64_t word_count = r.word();
  if (word_count > (r.in.size() - r.at) / 8) throw InputError("checkpoint: truncated");
  std::vector<std::uint64_t> words(static_cast<std::size_t>(word_count));
  for (auto& v : words) v = r.word();
  if (m.ignition) m.ignition->restore(words);
  else if (!words.empty()) throw InputError("checkpoint: has an ignition state, the model runs none");
  const std::uint64_t queued = r.word();
  if (queued > (r.in.size() - r.at) / 24) throw InputError("checkpoint: truncated");
  m.ignition_queue.assign(static_cast<std::size_t>(queued), Ignition{});
  for (Ignition& g : m.ignition_queue) {
    r.io(g.building);
    const std::uint64_t cause = r.word();
    if (cause > static_cast<std::uint64_t>(IgnitionCause::kSpread)) throw InputError("checkpoint: corrupt ignition state");
    g.cause = static_cast<IgnitionCause>(cause);
    r.io(g.source);
  }
  if (r.at != r.in.size()) throw InputError("checkpoint: trailing bytes");
  *impl_ = std::move(m);
}

}  // namespace fais::sim_fire
