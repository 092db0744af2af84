// The parts of fais::sim_fire_core that need none of FireModel's internals: reading FireConfig
// from the map's config, the report helpers, checkpoint files, and the standalone runner with its CSV
// (rcrs-model.md 1.11 and 5).

#include "fais/sim_fire/fire_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

#include "fais/core/error.hpp"

namespace fais::sim_fire {

namespace {

[[noreturn]] void bad_value(const Config& c, const std::string& key, const std::string& fault) {
  const auto at = c.origin(key);
  throw InputError((at ? at->file + ":" + std::to_string(at->line) + ": " : std::string()) + key + ": " + fault);
}

std::string text_of(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double number(const Config& c, const std::string& key, double fallback, double min, bool min_open = false,
              double max = std::numeric_limits<double>::infinity()) {
  const double v = c.get_double(key, fallback);
  if (!std::isfinite(v)) bad_value(c, key, "must be a finite number, got " + text_of(v));
  if (v < min || (min_open && v == min))
    bad_value(c, key, std::string("must be ") + (min_open ? "> " : ">= ") + text_of(min) + ", got " + text_of(v));
  if (v > max) bad_value(c, key, "must be <= " + text_of(max) + ", got " + text_of(v));
  return v;
}

int integer(const Config& c, const std::string& key, std::int64_t fallback, std::int64_t min) {
  const std::int64_t v = c.get_int(key, fallback);
  if (v < min) bad_value(c, key, "must be >= " + std::to_string(min) + ", got " + std::to_string(v));
  if (v > std::numeric_limits<int>::max()) bad_value(c, key, "is too large: " + std::to_string(v));
  return static_cast<int>(v);
}

/// The server reads `key`; the fire.* synonym the agents see is the fallback when it is absent.
int tank_key(const Config& c, const std::string& key, const std::string& synonym, int fallback) {
  return integer(c, key, integer(c, synonym, fallback, 0), 0);
}

}  // namespace

// ---- Config ------------------------------------------------------------------------------

FireConfig FireConfig::from(const Config& config) {
  FireConfig c;
  const char* names[3] = {"wooden", "steel", "concrete"};
  for (std::size_t m = 0; m < 3; ++m) {
    const std::string p = std::string("resq-fire.") + names[m];
    MaterialConstants& k = c.materials[m];
    k.energy_per_m3 = number(config, p + "_energy", k.energy_per_m3, 0);
    k.capacity_per_m3 = number(config, p + "_capacity", k.capacity_per_m3, 0, true);
    k.ignition_c = number(config, p + "_ignition", k.ignition_c, 0, true);
  }
  c.cell_size_mm = integer(config, "resq-fire.cell_size", c.cell_size_mm, 1);
  c.air_cell_heat_capacity = number(config, "resq-fire.air_cell_heat_capacity", c.air_cell_heat_capacity, 0, true);
  c.air_to_air_flow = number(config, "resq-fire.air_to_air_flow", c.air_to_air_flow, 0);
  c.air_to_building_flow = number(config, "resq-fire.air_to_building_flow", c.air_to_building_flow, 0);
  c.energy_loss = number(config, "resq-fire.energy_loss", c.energy_loss, 0, false, 1);
  c.radiation_coefficient = number(config, "resq-fire.radiation_coefficient", c.radiation_coefficient, 0);
  c.water_thermal_capacity = number(config, "resq-fire.water_thermal_capacity", c.water_thermal_capacity, 0);
  c.gamma = number(config, "resq-fire.gamma", c.gamma, 0);
  c.burn_rate_average = number(config, "resq-fire.burn-rate-average", c.burn_rate_average, 0);
  c.burn_rate_sd = number(config, "resq-fire.burn-rate-variance", c.burn_rate_sd, 0);
  c.tank_maximum_l = tank_key(config, "resq-fire.water_capacity", "fire.tank.maximum", c.tank_maximum_l);
  c.initial_water_l = integer(config, "fire.tank.maximum", c.tank_maximum_l, 0);
  c.refuge_refill_l = tank_key(config, "resq-fire.water_refill_rate", "fire.tank.refill_rate", c.refuge_refill_l);
  c.hydrant_refill_l =
      tank_key(config, "resq-fire.water_hydrant_refill_rate", "fire.tank.refill_hydrant_rate", c.hydrant_refill_l);
  c.max_distance_mm = tank_key(config, "resq-fire.water_distance", "fire.extinguish.max-distance", c.max_distance_mm);
  c.max_water_per_cycle_l =
      tank_key(config, "resq-fire.max_extinguish_power_sum", "fire.extinguish.max-sum", c.max_water_per_cycle_l);
  const auto flag = [&](const char* server_key, const char* file_key, bool fallback) {
    return config.get_bool(server_key, config.get_bool(file_key, fallback));
  };
  c.refuge_inflammable = config.get_bool("resq-fire.refuge_inflammable", c.refuge_inflammable);
  c.fire_station_inflammable =
      flag("resq-fire.fire_station_inflammable", "resq-fire.firestation_inflammable", c.fire_station_inflammable);
  c.police_office_inflammable =
      flag("resq-fire.police_office_inflammable", "resq-fire.policeoffice_inflammable", c.police_office_inflammable);
  c.ambulance_centre_inflammable = flag("resq-fire.ambulance_center_inflammable",
                                        "resq-fire.ambulancecenter_inflammable", c.ambulance_centre_inflammable);
  c.count_closing_wall = config.get_bool("fais.fire.count-closing-wall", c.count_closing_wall);
  if (const auto old = config.origin("fais.fire.same-gaussian-for-all")) {
    // Renamed when the default became the server's: say so rather than ignore a user's choice.
    throw InputError(old->file + ":" + std::to_string(old->line) +
                     ": fais.fire.same-gaussian-for-all is gone; the server's single sequence is the default now, "
                     "and fais.fire.independent-burn-rates: true gives each building its own");
  }
  c.independent_burn_rates = config.get_bool("fais.fire.independent-burn-rates", c.independent_burn_rates);
  c.ignition = IgnitionConfig::from(config);
  return c;
}

IgnitionConfig IgnitionConfig::from(const Config& config) {
  IgnitionConfig c;
  c.random_lambda = number(config, "ignition.random.lambda", c.random_lambda, 0);
  c.gas_station_range_mm = integer(config, "ignition.gas_station.explosion.range", c.gas_station_range_mm, 0);
  c.enabled = config.get_bool("fais.fire.ignition", c.enabled);
  return c;
}

const MaterialConstants& FireConfig::material(Material m) const {
  return materials[std::min<std::size_t>(static_cast<std::size_t>(m), 2)];
}

// ---- Reports ----------------------------------------------------------------------------

const char* to_string(ExtinguishVerdict v) {
  constexpr const char* names[kExtinguishVerdicts] = {
      "accepted", "unknown brigade", "target not a building", "over the per-cycle sum", "tank too low",
      "out of range", "negative water"};
  return names[static_cast<std::size_t>(v)];
}

double EnergyAccount::total_residual() const {
  double r = air_before + air_diffusion - air_after;
  for (const BuildingEnergy& b : buildings) r += b.residual() - b.air;  // building air is the grid's loss
  return r;
}

// ---- Checkpoint files -------------------------------------------------------------------

void FireModel::save_file(const std::filesystem::path& file) const {
  const std::string bytes = save();
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw Error("checkpoint: cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw Error("checkpoint: cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
}

void FireModel::restore_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": checkpoint: cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  try {
    restore(s.str());
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

// ---- Standalone runs ---------------------------------------------------------------------

CycleRow summarise(const FireModel& model, const Map& map) {
  constexpr std::array<double, 9> kFactor{1.0, 0.66, 0.33, 0.0, 0.90, 0.75, 0.5, 0.25, 0.0};
  const auto buildings = model.buildings();
  if (buildings.size() != map.buildings.size()) throw Error("summarise: the model is of another map");
  CycleRow row;
  row.cycle = model.cycle();
  double weighted = 0, weight = 0, burnt = 0, area = 0;
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const Fieryness f = buildings[i].fieryness();
    const double total = map.buildings[i].total_area_m2();
    weighted += total * map.buildings[i].importance * kFactor[static_cast<std::size_t>(f)];
    weight += total * map.buildings[i].importance;
    area += total;
    if (f != Fieryness::kUnburnt && f != Fieryness::kWaterDamage) burnt += total;
    row.burning += on_fire(f);
    row.burnt_out += f == Fieryness::kBurntOut;
  }
  row.damage_score = weight > 0 ? weighted / weight : 1.0;
  row.burnt_area_ratio = area > 0 ? burnt / area : 0.0;
  return row;
}

std::vector<CycleRow> run_standalone(const World& world, const Config& config, std::uint64_t seed, int cycles,
                                     ViewFactors view_factors) {
  Scenario no_brigades = world.scenario;
  no_brigades.agents.clear();
  FireModel model(world.map, no_brigades, FireConfig::from(config), std::move(view_factors), seed);
  std::vector<CycleRow> rows;
  rows.reserve(static_cast<std::size_t>(std::max(cycles, 0)));
  for (int c = 0; c < cycles; ++c) {
    const StepReport report = model.step();
    rows.push_back(summarise(model, world.map));
    for (const Ignition& g : report.ignitions) ++rows.back().ignitions[static_cast<std::size_t>(g.cause)];
  }
  return rows;
}

void write_csv(std::ostream& out, std::span<const CycleRow> rows) {
  out << "cycle,burning,burnt_out,burnt_area_ratio,damage_score,ignited_scenario,ignited_random,ignited_gas_station,"
         "ignited_spread\n";
  char line[160];
  for (const CycleRow& r : rows) {
    std::snprintf(line, sizeof line, "%d,%u,%u,%.6f,%.6f,%u,%u,%u,%u\n", r.cycle, r.burning, r.burnt_out,
                  r.burnt_area_ratio, r.damage_score, r.ignitions[0], r.ignitions[1], r.ignitions[2], r.ignitions[3]);
    out << line;
  }
}

void write_csv(const std::filesystem::path& file, std::span<const CycleRow> rows) {
  std::ofstream out(file, std::ios::trunc);
  write_csv(out, rows);
  if (!out.flush()) throw Error("cannot write " + file.string());
}

}  // namespace fais::sim_fire
