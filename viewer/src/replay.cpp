#include "fais/viewer/replay.hpp"

#include <fstream>
#include <optional>
#include <set>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/kernel.hpp"

namespace fais::viewer {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not JSON (" + e.what() + ")");
  }
}

fs::path from_root(const fs::path& root, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? p : root / p;
}

// The kernel's own config files, from its command line in run.json, so that closures are the
// ones the kernel applied (map config, then --closures, then each --config, as kernel_node merges).
std::vector<kernel::RoadClosure> kernel_closures(const json& run, const fs::path& map_dir, std::optional<std::uint64_t> seed,
                                                 const fs::path& root) {
  Config config = gis::load_map_config(map_dir, seed);
  for (const json& process : run.value("processes", json::array())) {
    if (process.value("name", "") != "kernel" || !process.contains("argv")) continue;
    const auto argv = process["argv"].get<std::vector<std::string>>();
    for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
      if (argv[i] == "--closures" || argv[i] == "--config") config.merge_file(from_root(root, argv[i + 1]));
    }
  }
  return kernel::parse_closures(config);
}

// Reports are optional: a crashed agent writes none, and only FAIS brigades list their targets.
std::map<EntityId, std::vector<TargetChange>> read_targets(const fs::path& folder) {
  std::map<EntityId, std::vector<TargetChange>> out;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("agent_") || entry.path().extension() != ".json") continue;
    const json report = read_json_file(entry.path());
    if (!report.contains("targets") || !report.contains("agent")) continue;
    try {
      auto& list = out[report["agent"].get<EntityId>()];
      for (const json& t : report["targets"]) {
        list.push_back({t.at("cycle").get<int>(), t.at("plan").get<std::string>(), t.at("target").get<EntityId>()});
      }
    } catch (const json::exception& e) {
      throw InputError(entry.path().string() + ": targets: " + e.what());
    }
  }
  return out;
}

const char* use_name(BuildingUse use) {
  switch (use) {
    case BuildingUse::kOrdinary: return "ordinary";
    case BuildingUse::kRefuge: return "refuge";
    case BuildingUse::kGasStation: return "gas station";
    case BuildingUse::kFireStation: return "fire station";
    case BuildingUse::kPoliceOffice: return "police office";
    case BuildingUse::kAmbulanceCentre: return "ambulance centre";
  }
  return "ordinary";
}

json outline(const Area& area) {
  json out = json::array();
  for (const Point& p : area.apexes) {
    out.push_back(p.x);
    out.push_back(p.y);
  }
  return out;
}

}  // namespace

Replay read_replay(const fs::path& run_folder, const fs::path& root) {
  if (!fs::is_directory(run_folder)) throw InputError(run_folder.string() + ": no such run folder");
  Replay replay;
  replay.folder = run_folder;
  const fs::path run_json = run_folder / "run.json";
  if (!fs::is_regular_file(run_json)) throw InputError(run_json.string() + ": missing (not a run folder of fais run?)");
  const fs::path record = run_folder / "run.sqlite";
  if (!fs::is_regular_file(record)) throw InputError(record.string() + ": missing (the kernel recorded nothing)");
  replay.run = read_json_file(run_json);

  const json& run = replay.run;
  fs::path map_dir;
  gis::LoadOptions load;
  try {
    if (!run.contains("map") || !run["map"].contains("dir")) throw InputError(run_json.string() + ": no map.dir");
    map_dir = from_root(root, run["map"]["dir"].get<std::string>());
    const json options = run.value("options", json::object());
    if (options.contains("seed")) load.seed = options["seed"].get<std::uint64_t>();
    if (options.contains("scenario")) load.scenario = from_root(root, options["scenario"].get<std::string>());
  } catch (const json::exception& e) {
    throw InputError(run_json.string() + ": " + e.what());
  }
  try {
    replay.world = gis::load_map_folder(map_dir, load);
    replay.closures = kernel_closures(run, map_dir, load.seed, root);
  } catch (const Error& e) {
    // The loader names the file; say which run sent us there.
    throw InputError(std::string(e.what()) + " (the map of " + run_json.string() + ")");
  }

  try {
    replay.cycles = kernel::RunRecord::read_cycles(record);
    replay.building_changes = kernel::RunRecord::read_building_changes(record);
    replay.agent_states = kernel::RunRecord::read_agent_states(record);
    replay.ignitions = kernel::RunRecord::read_ignitions(record);
  } catch (const Error& e) {
    throw InputError(e.what());  // already "<file>: ..."
  }
  replay.targets = read_targets(run_folder);
  return replay;
}

std::map<EntityId, int> fieryness_at(const std::vector<kernel::Recorded<kernel::BuildingChangeRow>>& changes, int cycle) {
  std::map<EntityId, int> out;
  for (const auto& change : changes) {
    if (change.cycle > cycle) break;
    out[change.row.building] = change.row.fieryness;
  }
  return out;
}

json map_json(const Map& map) {
  json out;
  out["extent"] = {map.extent.x, map.extent.y};
  json buildings = json::array();
  for (const Building& b : map.buildings) {
    buildings.push_back({{"id", b.id}, {"outline", outline(b)}, {"centroid", {b.centroid.x, b.centroid.y}}, {"use", use_name(b.use)}});
  }
  out["buildings"] = std::move(buildings);
  json roads = json::array();
  for (const Road& r : map.roads) {
    json road = {{"id", r.id}, {"outline", outline(r)}, {"centroid", {r.centroid.x, r.centroid.y}}};
    if (r.hydrant) road["hydrant"] = true;
    roads.push_back(std::move(road));
  }
  out["roads"] = std::move(roads);
  return out;
}

json agent_json(const AgentStart& agent, bool controlled) {
  return {{"id", agent.id},
          {"kind", agent.kind == AgentKind::kFireStation ? "station" : "brigade"},
          {"controlled", controlled},
          {"states", json::array()},
          {"targets", json::array()}};
}

json replay_json(const Replay& replay) {
  const Map& map = replay.world.map;
  const json options = replay.run.value("options", json::object());
  json out;
  out["run"] = {{"folder", replay.folder.string()},
                {"map", map.name},
                {"seed", options.value("seed", json())},
                {"team", options.value("team", "")},
                {"status", replay.run.value("status", "")},
                {"cycles", replay.cycles.size()}};
  out.update(map_json(map));
  json closures = json::array();
  for (const auto& c : replay.closures) closures.push_back({{"road", c.road}, {"open_at", c.open_at_cycle}});
  out["closures"] = std::move(closures);

  json cycles = json::array(), scores = json::array(), on_fire = json::array();
  for (const auto& c : replay.cycles) {
    cycles.push_back(c.cycle);
    scores.push_back(c.building_damage_score);  // NaN (SQL NULL) dumps as null
    on_fire.push_back(c.buildings_on_fire);
  }
  out["cycles"] = std::move(cycles);
  out["scores"] = std::move(scores);
  out["on_fire"] = std::move(on_fire);

  // Temperature-only rows are most of the table and the page colours by fieryness alone.
  json fieryness = json::array();
  std::map<EntityId, int> current;
  for (const auto& change : replay.building_changes) {
    auto [it, added] = current.try_emplace(change.row.building, 0);
    if (!added && it->second == change.row.fieryness) continue;
    if (added && change.row.fieryness == 0) continue;
    it->second = change.row.fieryness;
    fieryness.push_back({change.cycle, change.row.building, change.row.fieryness});
  }
  out["fieryness"] = std::move(fieryness);
  json ignitions = json::array();
  for (const auto& g : replay.ignitions) ignitions.push_back({g.cycle, g.row.building, g.row.cause, g.row.source});
  out["ignitions"] = std::move(ignitions);

  std::set<EntityId> controlled;
  for (const json& id : options.value("agents", json::array())) controlled.insert(id.get<EntityId>());
  std::map<EntityId, json> agents;
  for (const AgentStart& a : replay.world.scenario.agents) {
    agents[a.id] = agent_json(a, controlled.contains(a.id));
  }
  for (const auto& s : replay.agent_states) {
    auto it = agents.find(s.row.agent);
    if (it == agents.end()) continue;  // not in the scenario the map loaded: nothing to draw it as
    it->second["states"].push_back({s.cycle, s.row.x, s.row.y, s.row.water_l, s.row.hp, s.row.status});
  }
  for (const auto& [agent, list] : replay.targets) {
    auto it = agents.find(agent);
    if (it == agents.end()) continue;
    for (const TargetChange& t : list) it->second["targets"].push_back({t.cycle, t.plan, t.target});
  }
  json agent_list = json::array();
  for (auto& [id, a] : agents) agent_list.push_back(std::move(a));
  out["agents"] = std::move(agent_list);
  return out;
}

}  // namespace fais::viewer
