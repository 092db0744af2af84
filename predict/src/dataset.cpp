#include "fais/predict/dataset.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/predict/radiation.hpp"
#include "fais/sim_fire/fire_model.hpp"
#include "fais/sim_fire/view_factors.hpp"

namespace fais::predict {

namespace {

bool burning(sim_fire::Fieryness f) { return sim_fire::on_fire(f); }

/// Litres that would bring the building below its ignition point now (rcrs-model.md 1.8: a litre
/// removes water_thermal_capacity of energy from a burning building).
double water_to_put_out(const sim_fire::BuildingState& b, const sim_fire::FireConfig& c) {
  const double above = b.energy - b.ignition_c * b.capacity;
  return above > 0 ? above / c.water_thermal_capacity : 0.0;
}

void run_scenario(const World& city, const Layout& layout, const sim_fire::FireConfig& fire_config, const sim_fire::ViewFactors& factors,
                  const DatasetOptions& options, const std::string& map_name, int scenario, std::uint64_t seed, std::vector<Example>& out) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto& buildings = city.map.buildings;
  // Random fire starts: 1-6 inflammable ordinary buildings.
  std::vector<EntityId> candidates;
  for (const Building& b : buildings) {
    if (b.use == BuildingUse::kOrdinary) candidates.push_back(b.id);
  }
  std::shuffle(candidates.begin(), candidates.end(), rng);
  World world = city;
  const int fires = 1 + static_cast<int>(rng() % 6);
  world.scenario.fires.assign(candidates.begin(), candidates.begin() + std::min<std::size_t>(candidates.size(), static_cast<std::size_t>(fires)));
  sim_fire::FireModel model(world, fire_config, factors, seed);
  // Partial sight, drawn per scenario (see observe); spraying of up to `sprays` buildings a cycle.
  const double p_any = 0.05 + 0.25 * u(rng);
  const double p_fire = 0.4 + 0.5 * u(rng);
  const int sprays = static_cast<int>(rng() % 7);
  const std::size_t n = buildings.size();
  std::vector<std::vector<sim_fire::Fieryness>> truth;  // truth[cycle][building], cycle 0 = after ignition
  std::vector<std::vector<double>> water_need;
  std::map<int, Knowledge> known_at;  // by cycle, at the sampled cycles only
  Knowledge knowledge(n);
  auto observe = [&](int cycle) {
    std::vector<sim_fire::Fieryness> f(n);
    std::vector<double> w(n);
    const auto states = model.buildings();
    for (std::size_t i = 0; i < n; ++i) {
      f[i] = states[i].fieryness();
      w[i] = burning(f[i]) ? water_to_put_out(states[i], fire_config) : 0.0;
    }
    // Brigades gather at fires and see 30 m around them (perception.los.max-distance): a burning
    // building and its near neighbours are seen with p_fire, the rest of the city with p_any.
    std::vector<char> near_fire(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!burning(f[i])) continue;
      near_fire[i] = 1;
      for (const Layout::Near& nb : layout.near(static_cast<int>(i))) {
        if (nb.distance_m < kBandEdges_m[1]) near_fire[static_cast<std::size_t>(nb.building)] = 1;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double p = near_fire[i] ? p_fire : p_any;
      if (u(rng) < p) knowledge[i] = knowledge[i].then(cycle, static_cast<int>(f[i]), static_cast<int>(states[i].temperature_c()));
    }
    truth.push_back(std::move(f));
    water_need.push_back(std::move(w));
    if (cycle % options.sample_every == 0) known_at[cycle] = knowledge;  // what examples are taken from
  };
  observe(0);
  for (int cycle = 1; cycle <= options.cycles; ++cycle) {
    // Random spraying on buildings burning now, by brigades with water, standing in the building.
    std::vector<std::size_t> on_fire;
    for (std::size_t i = 0; i < n; ++i) {
      if (burning(truth.back()[i])) on_fire.push_back(i);
    }
    std::shuffle(on_fire.begin(), on_fire.end(), rng);
    const auto tanks = model.brigades();
    std::size_t next_tank = 0;
    for (int s = 0; s < sprays && s < static_cast<int>(on_fire.size()); ++s) {
      while (next_tank < tanks.size() && tanks[next_tank].water_l < 1000) ++next_tank;
      if (next_tank >= tanks.size()) break;
      const Building& target = buildings[on_fire[static_cast<std::size_t>(s)]];
      model.set_brigade_position(tanks[next_tank].id, target.id, target.centroid);
      model.add_extinguish({tanks[next_tank].id, target.id, 1000 + 1000 * static_cast<int>(rng() % 3)});
      ++next_tank;
    }
    model.step();
    observe(cycle);
  }
  const int last_horizon = kHorizons.back();
  for (int t = options.sample_every; t + last_horizon <= options.cycles; t += options.sample_every) {
    const Knowledge& k = known_at.at(t);
    // The fire-model baseline: a fresh city where every building the station has news of is as
    // last reported (temperature, heating ones too; fuel from fieryness: 1-3 burn above 66%,
    // 33%, 0% of it, 5-7 are burnt down to the same bands), everything else cold and whole, run
    // forward.
    World believed = city;
    believed.scenario.fires.clear();
    std::array<std::vector<char>, kHorizons.size()> model_burns;
    {
      sim_fire::FireModel forward(believed, fire_config, factors, seed ^ static_cast<std::uint64_t>(t));
      static constexpr std::array<double, 9> kFuelShare{1.0, 0.83, 0.5, 0.17, 1.0, 0.83, 0.5, 0.17, 0.0};
      for (std::size_t i = 0; i < n; ++i) {
        if (k[i].cycle < 0 || (k[i].fieryness == 0 && k[i].temperature_c <= 0)) continue;
        forward.assume(buildings[i].id, k[i].temperature_c, kFuelShare[static_cast<std::size_t>(std::clamp(k[i].fieryness, 0, 8))]);
      }
      std::vector<char> ever(n, 0);
      for (int d = 1; d <= last_horizon; ++d) {
        forward.step();
        const auto states = forward.buildings();
        for (std::size_t i = 0; i < n; ++i) {
          if (burning(states[i].fieryness())) ever[i] = 1;
        }
        for (std::size_t h = 0; h < kHorizons.size(); ++h) {
          if (kHorizons[h] == d) model_burns[h] = ever;
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const sim_fire::Fieryness now = truth[static_cast<std::size_t>(t)][i];
      const bool can_ignite = now == sim_fire::Fieryness::kUnburnt || now == sim_fire::Fieryness::kWaterDamage;
      Example e;
      e.map = map_name;
      e.scenario = scenario;
      e.cycle = t;
      e.building = buildings[i].id;
      if (can_ignite) {
        // The station's candidates: buildings near a fire it knows.
        bool near_known_fire = false;
        for (const Layout::Near& nb : layout.near(static_cast<int>(i))) {
          if (known_burning(k[static_cast<std::size_t>(nb.building)])) {
            near_known_fire = true;
            break;
          }
        }
        if (!near_known_fire || !model.buildings()[i].inflammable) continue;
        e.kind = Example::Kind::kIgnite;
        for (std::size_t h = 0; h < kHorizons.size(); ++h) e.model_says[h] = model_burns[h][i];
        for (std::size_t h = 0; h < kHorizons.size(); ++h) {
          for (int d = 1; d <= kHorizons[h]; ++d) {
            if (burning(truth[static_cast<std::size_t>(t + d)][i])) e.ignites[h] = 1;
          }
        }
      } else if (burning(now) && known_burning(k[i])) {
        e.kind = Example::Kind::kWater;
        e.water_l = water_need[static_cast<std::size_t>(t)][i];
      } else {
        continue;
      }
      e.x = features(layout, k, static_cast<int>(i), t);
      out.push_back(std::move(e));
    }
  }
}

}  // namespace

std::vector<Example> generate_dataset(const DatasetOptions& options, const std::function<void(int, int)>& progress) {
  if (options.maps.empty()) throw InputError("dataset: no map folders given");
  if (options.scenarios_per_map <= 0 || options.cycles <= kHorizons.back() || options.sample_every <= 0) {
    throw InputError("dataset: scenarios, cycles (> " + std::to_string(kHorizons.back()) + ") and sampling must be positive");
  }
  std::vector<Example> out;
  const int total = options.scenarios_per_map * static_cast<int>(options.maps.size());
  int done = 0;
  for (std::size_t m = 0; m < options.maps.size(); ++m) {
    // One city per map (its own random.seed: floors, materials and the view factors' rays), so
    // the view factors are computed or loaded once; scenarios differ in fires, burn-rate draws,
    // spraying and sight.
    const World city = gis::load_map_folder(options.maps[m], gis::LoadOptions{});
    const Config config = gis::load_map_config(options.maps[m], std::nullopt);
    sim_fire::FireConfig fire_config = sim_fire::FireConfig::from(config);
    // The networks learn how fire spreads between buildings; new fires from nowhere (1.12) are
    // not theirs to predict, and would only be noise in the labels.
    fire_config.ignition.enabled = false;
    const sim_fire::ViewFactors factors =
        sim_fire::load_or_compute(city.map, sim_fire::RadiationConfig::from(config), city.seed, options.cache_dir);
    const Layout layout(city.map, radiation_into(city.map, fire_config, factors));
    for (int s = 1; s <= options.scenarios_per_map; ++s) {
      const std::uint64_t seed = options.seed * 1'000'003ULL + m * 10'007ULL + static_cast<std::uint64_t>(s);
      run_scenario(city, layout, fire_config, factors, options, city.map.name, s, seed, out);
      if (progress) progress(++done, total);
    }
  }
  return out;
}

namespace {

std::string csv_header() {
  std::string h = "map,scenario,cycle,building,kind";
  for (const std::string& name : feature_names()) h += "," + name;
  return h + ",ignites_1,ignites_3,ignites_5,water_l,model_1,model_3,model_5";
}

}  // namespace

void write_csv(std::ostream& out, const std::vector<Example>& examples) {
  out << csv_header() << '\n';
  char number[32];
  for (const Example& e : examples) {
    out << e.map << ',' << e.scenario << ',' << e.cycle << ',' << e.building << ',' << (e.kind == Example::Kind::kIgnite ? "ignite" : "water");
    for (const float v : e.x) {
      std::snprintf(number, sizeof number, ",%.6g", static_cast<double>(v));
      out << number;
    }
    std::snprintf(number, sizeof number, ",%.1f", e.water_l);
    out << ',' << e.ignites[0] << ',' << e.ignites[1] << ',' << e.ignites[2] << number << ',' << e.model_says[0] << ',' << e.model_says[1] << ','
        << e.model_says[2] << '\n';
  }
}

std::vector<Example> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the dataset");
  std::string line;
  std::getline(in, line);
  if (line != csv_header()) throw InputError(file.string() + ":1: the header is not this version's features (" + std::to_string(kFeatures) + " of them); make the dataset again");
  std::vector<Example> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    const std::size_t want = 5 + kFeatures + 7;
    auto fault = [&](const std::string& what) { return InputError(file.string() + ":" + std::to_string(line_no) + ": " + what); };
    if (cells.size() != want) throw fault(std::to_string(cells.size()) + " cells, expected " + std::to_string(want));
    Example e;
    e.map = cells[0];
    try {
      e.scenario = std::stoi(cells[1]);
      e.cycle = std::stoi(cells[2]);
      e.building = std::stoll(cells[3]);
      if (cells[4] != "ignite" && cells[4] != "water") throw fault("kind '" + cells[4] + "' is neither ignite nor water");
      e.kind = cells[4] == "ignite" ? Example::Kind::kIgnite : Example::Kind::kWater;
      for (int k = 0; k < kFeatures; ++k) e.x[static_cast<std::size_t>(k)] = std::stof(cells[static_cast<std::size_t>(5 + k)]);
      for (int h = 0; h < 3; ++h) e.ignites[static_cast<std::size_t>(h)] = std::stoi(cells[static_cast<std::size_t>(5 + kFeatures + h)]);
      e.water_l = std::stod(cells[static_cast<std::size_t>(5 + kFeatures + 3)]);
      for (int h = 0; h < 3; ++h) e.model_says[static_cast<std::size_t>(h)] = std::stoi(cells[static_cast<std::size_t>(5 + kFeatures + 4 + h)]);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      throw fault("a cell is not a number");
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace fais::predict
