// A map folder -> World: config, geometry, scenario, randomised floors and materials, and the
// fire station FAIS needs (rcrs-model.md 2.1-2.3).

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/gis/map_loader.hpp"

namespace fais::gis {
namespace {

/// Draws an index with the given weights. Our own loop over a 64-bit Mersenne Twister rather
/// than std::discrete_distribution, whose algorithm the standard leaves to the library: the same
/// seed must give the same city everywhere.
std::size_t draw_weighted(std::mt19937_64& rng, const std::vector<std::int64_t>& weights) {
  std::int64_t total = 0;
  for (std::int64_t w : weights) total += w;
  if (total <= 0) return 0;
  std::int64_t r = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(total));
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (r < weights[i]) return i;
    r -= weights[i];
  }
  return weights.size() - 1;
}

std::vector<std::int64_t> weights(const Config& config, const std::string& prefix, int first, int last) {
  std::vector<std::int64_t> w;
  for (int i = first; i <= last; ++i) {
    const std::int64_t v = config.get_int(prefix + std::to_string(i), 0);
    if (v < 0) {
      const auto o = config.origin(prefix + std::to_string(i));
      throw InputError(o->file + ":" + std::to_string(o->line) + ": " + prefix + std::to_string(i) + ": a weight cannot be negative");
    }
    w.push_back(v);
  }
  return w;
}

}  // namespace

void place_floors_and_materials(Map& map, const Config& config, std::uint64_t seed) {
  const bool floors = config.get_bool("gis.map.floor-placement.random", false);
  const bool codes = config.get_bool("gis.map.building-code-placement.random", false);
  if (!floors && !codes) return;
  // gis.map.max-floor defaults to 3 and no map sets it, so floor-rate.4/.5 are unused (2.3).
  const int max_floor = static_cast<int>(config.get_int("gis.map.max-floor", 3));
  if (max_floor < 1 || max_floor > 1000) {
    const auto at = config.origin("gis.map.max-floor");
    throw InputError((at ? at->file + ":" + std::to_string(at->line) + ": " : std::string()) +
                     "gis.map.max-floor: must be 1..1000, got " + std::to_string(max_floor));
  }
  const auto floor_w = weights(config, "gis.map.floor-placement.random.floor-rate.", 1, max_floor);
  const auto code_w = weights(config, "gis.map.building-code-placement.random.code-rate.", 0, 2);
  std::mt19937_64 rng(seed);
  for (Building& b : map.buildings) {  // ascending id order, so the draw is independent of file order
    if (floors) b.floors = static_cast<int>(draw_weighted(rng, floor_w)) + 1;
    if (codes) b.material = static_cast<Material>(draw_weighted(rng, code_w));
  }
}

void ensure_fire_station(Map& map, Scenario& scenario, const Notes& notes) {
  if (scenario.count(AgentKind::kFireStation) > 0) return;
  const double cx = map.extent.x / 2.0, cy = map.extent.y / 2.0;
  Building* best = nullptr;
  double best_d = 0;
  for (Building& b : map.buildings) {
    if (b.use != BuildingUse::kOrdinary) continue;
    if (std::find(scenario.fires.begin(), scenario.fires.end(), b.id) != scenario.fires.end()) continue;
    const double d = std::hypot(b.centroid.x - cx, b.centroid.y - cy);
    if (best == nullptr || d < best_d) {  // buildings are in id order: the lowest id wins a tie
      best = &b;
      best_d = d;
    }
  }
  if (best == nullptr) throw InputError(map.name + ": the scenario has no fire station and no ordinary building to put one in");
  best->use = BuildingUse::kFireStation;
  scenario.agents.insert(scenario.agents.begin(), AgentStart{best->id, AgentKind::kFireStation, best->id});
  scenario.fire_station_added = true;
  if (notes) {
    notes(map.name + ": the scenario has no fire station; FAIS placed one in building " + std::to_string(best->id) +
          ", the ordinary building nearest the map's centre");
  }
}

Config load_map_config(const std::filesystem::path& map_dir, std::optional<std::uint64_t> seed) {
  const auto dir = map_dir / "config";
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": no config folder in the map folder");
  Config c;
  if (std::filesystem::exists(dir / "kernel.cfg")) {
    c = Config::load(dir / "kernel.cfg");
  } else {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".cfg") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(dir.string() + ": no .cfg files");
    for (const auto& f : files) c.merge_file(f);
  }
  // The server has one random.seed for every component (common.cfg: "Random seed for all
  // components"); --seed is that key, so it reseeds the city as well as the fire.
  if (seed) c.set("random.seed", std::to_string(*seed), "--seed");
  return c;
}

World load_map_folder(const std::filesystem::path& map_dir, const LoadOptions& options) {
  if (!std::filesystem::is_directory(map_dir)) throw InputError(map_dir.string() + ": not a map folder (no such directory)");
  const Config config = load_map_config(map_dir, options.seed);
  // gis.cfg may name other files; paths in it are the server author's machine, so only the
  // file names are used, inside this folder's map/.
  const std::string gml_name = std::filesystem::path(config.get_string("gis.map.file", "map.gml")).filename().string();
  const std::string scen_name = std::filesystem::path(config.get_string("gis.map.scenario", "scenario.xml")).filename().string();
  World world;
  const Notes warn = [&](const std::string& line) {
    world.warnings.push_back(line);
    if (options.warnings) options.warnings(line);
  };
  GmlOptions gml;
  gml.round_to_mm = config.get_bool("fais.gis.round-coordinates", false);
  gml.warnings = warn;
  world.map = read_gml(map_dir / "map" / gml_name, gml);
  world.map.name = std::filesystem::weakly_canonical(map_dir).filename().string();
  const std::int64_t seed = config.get_int("random.seed", 0);
  world.seed = static_cast<std::uint64_t>(seed);
  place_floors_and_materials(world.map, config, world.seed);
  world.scenario = read_scenario(options.scenario.value_or(map_dir / "map" / scen_name), world.map, options.notes, warn);
  ensure_fire_station(world.map, world.scenario, options.notes);
  std::stable_sort(world.scenario.agents.begin(), world.scenario.agents.end(), [](const AgentStart& a, const AgentStart& b) {
    return a.kind != b.kind ? a.kind == AgentKind::kFireStation : a.id < b.id;
  });
  return world;
}

World load_map_folder(const std::filesystem::path& map_dir, const Notes& notes,
                      const std::optional<std::filesystem::path>& scenario) {
  LoadOptions options;
  options.scenario = scenario;
  options.notes = notes;
  return load_map_folder(map_dir, options);
}

Summary summarise(const World& world) {
  const Map& m = world.map;
  const Scenario& s = world.scenario;
  Summary out;
  out.buildings = m.buildings.size();
  out.roads = m.roads.size();
  out.nodes = m.gml_node_count;
  out.edges = m.gml_edge_count;
  out.refuges = s.refuges.size();
  out.hydrants = s.hydrants.size();
  out.gas_stations = s.gas_stations.size();
  out.fires = s.fires.size();
  out.brigades = s.count(AgentKind::kFireBrigade);
  out.stations = s.count(AgentKind::kFireStation);
  out.width_m = m.extent.x / 1000.0;
  out.height_m = m.extent.y / 1000.0;
  for (const Building& b : m.buildings) {
    out.ground_area_m2 += b.ground_area_m2;
    out.floor_area_m2 += b.total_area_m2();
    for (const AreaEdge& e : b.edges) out.passable_edges += e.passable();
  }
  for (const Road& r : m.roads) {
    for (const AreaEdge& e : r.edges) out.passable_edges += e.passable();
  }
  out.graph_components = static_cast<std::size_t>(RoadGraph(m).components().count);
  out.warnings = world.warnings.size();
  return out;
}

std::string format_summary(const World& world, const Summary& s) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(0);
  o << "map " << world.map.name << " (random.seed " << world.seed << ")\n"
    << "  buildings      " << s.buildings << "\n"
    << "  roads          " << s.roads << "\n"
    << "  nodes          " << s.nodes << "\n"
    << "  edges          " << s.edges << " (" << s.passable_edges << " passable area sides)\n"
    << "  refuges        " << s.refuges << "\n"
    << "  hydrants       " << s.hydrants << "\n"
    << "  gas stations   " << s.gas_stations << "\n"
    << "  fires          " << s.fires << "\n"
    << "  fire brigades  " << s.brigades << "\n"
    << "  fire stations  " << s.stations << (world.scenario.fire_station_added ? " (added by FAIS)" : "") << "\n";
  o.precision(1);
  o << "  extent         " << s.width_m << " m x " << s.height_m << " m\n";
  o.precision(0);
  o << "  ground area    " << s.ground_area_m2 << " m2\n"
    << "  floor area     " << s.floor_area_m2 << " m2\n"
    << "  road graph     " << s.buildings + s.roads << " areas in " << s.graph_components << " connected component(s)\n"
    << "  warnings       " << s.warnings << (s.warnings ? " (faults the server tolerates, handled as it does)" : "") << "\n";
  return o.str();
}

}  // namespace fais::gis
