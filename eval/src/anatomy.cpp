#include "fais/eval/anatomy.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "fais/core/error.hpp"
#include "fais/kernel/run_record.hpp"

namespace fais::eval {

namespace {

using kernel::RunRecord;

/// "target 247 water 500", as the kernel records the fire simulator's verdicts (kernel.cpp).
std::pair<EntityId, int> parse_check(const std::filesystem::path& record, int cycle, const std::string& detail) {
  int target = 0, water = 0;
  char tail = 0;
  if (std::sscanf(detail.c_str(), "target %d water %d%c", &target, &water, &tail) != 2)
    throw InputError(record.string() + ": cycle " + std::to_string(cycle) + ": extinguish_check '" + detail +
                     "' is not 'target T water W'");
  return {target, water};
}

}  // namespace

RunAnatomy anatomy_of(const std::filesystem::path& record) {
  RunAnatomy a;
  const auto cycles = RunRecord::read_cycles(record);
  for (const auto& c : cycles) {
    a.cycles = std::max(a.cycles, c.cycle);
    if (c.cycle < 0) continue;
    if (static_cast<std::size_t>(c.cycle) >= a.on_fire_by_cycle.size()) a.on_fire_by_cycle.resize(c.cycle + 1, 0);
    a.on_fire_by_cycle[c.cycle] = c.buildings_on_fire;
  }

  // Fieryness per building at the end of each cycle, from its changes (rows are by cycle).
  const auto changes = RunRecord::read_building_changes(record);
  std::map<EntityId, std::vector<std::pair<int, int>>> history;  // building -> (cycle, fieryness)
  for (const auto& c : changes) history[c.row.building].emplace_back(c.cycle, c.row.fieryness);
  const auto fieryness_after = [&](EntityId building, int cycle) {
    const auto it = history.find(building);
    if (it == history.end()) return 0;
    int f = 0;
    for (const auto& [at, value] : it->second) {
      if (at > cycle) break;
      f = value;
    }
    return f;
  };

  std::map<EntityId, int> first_fire;  // building -> cycle it first caught fire
  for (const auto& g : RunRecord::read_ignitions(record)) {
    ++a.ignitions[g.row.cause];
    first_fire.try_emplace(g.row.building, g.cycle);
  }
  a.buildings_ignited = static_cast<int>(first_fire.size());

  std::map<EntityId, int> first_water;  // building -> first cycle water landed on it after it caught fire
  for (const auto& c : RunRecord::read_commands(record)) {
    if (c.row.kind != "extinguish_check" || !c.row.accepted) continue;
    const auto [target, water] = parse_check(record, c.cycle, c.row.detail);
    a.water_l += water;
    a.water_by_fieryness[static_cast<std::size_t>(std::clamp(fieryness_after(target, c.cycle - 1), 0, 8))] += water;
    if (const auto h = history.find(target); h != history.end() && h->second.back().second == 8) a.water_on_burnt_out_l += water;
    const auto fire = first_fire.find(target);
    if (fire != first_fire.end() && c.cycle >= fire->second) first_water.try_emplace(target, c.cycle);
  }
  std::vector<int> waits;
  for (const auto& [building, cycle] : first_fire) {
    const auto w = first_water.find(building);
    if (w == first_water.end()) ++a.never_sprayed;
    else waits.push_back(w->second - cycle);
  }
  if (!waits.empty()) {
    std::sort(waits.begin(), waits.end());
    const std::size_t n = waits.size();
    a.median_cycles_to_water = n % 2 ? waits[n / 2] : (waits[n / 2 - 1] + waits[n / 2]) / 2.0;
  }

  // A centre is an agent in its own building: not a brigade.
  std::map<EntityId, int> tank;
  for (const auto& s : RunRecord::read_agent_states(record)) {
    if (s.row.agent == s.row.area) continue;
    const auto before = tank.find(s.row.agent);
    const bool refilled = before != tank.end() && s.row.water_l > before->second && s.row.hp > 0;
    ++a.brigade_cycles[refilled ? "refilling" : s.row.status];
    tank[s.row.agent] = s.row.water_l;
  }
  for (const auto& m : RunRecord::read_messages(record)) ++a.messages[m.row.fate];
  return a;
}

void add_station_knowledge(RunAnatomy& a, const std::filesystem::path& run_folder) {
  if (!std::filesystem::is_directory(run_folder)) return;
  for (const auto& entry : std::filesystem::directory_iterator(run_folder)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("agent_") || entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    nlohmann::json report;
    try {
      report = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      continue;  // a report cut short by a crash is not the station's knowledge
    }
    if (!report.contains("fires_known_by_cycle") || !report["fires_known_by_cycle"].is_array()) continue;
    const auto known = report["fires_known_by_cycle"].get<std::vector<int>>();
    double sum = 0;
    int cycles = 0;
    for (std::size_t c = 1; c < a.on_fire_by_cycle.size(); ++c) {
      const int burning = a.on_fire_by_cycle[c];
      if (burning <= 0) continue;
      // The station's sense of cycle c+1 carries what cycle c left burning.
      const int knew = c + 1 < known.size() ? known[c + 1] : 0;
      sum += std::min(1.0, static_cast<double>(knew) / burning);
      ++cycles;
    }
    if (cycles > 0) a.station_knew_share = sum / cycles;
    return;
  }
}

std::string anatomy_text(const RunAnatomy& a) {
  std::ostringstream out;
  char line[200];
  out << "cycles: " << a.cycles << "\n";
  out << "caught fire: " << a.buildings_ignited << " buildings;";
  for (const auto& [cause, n] : a.ignitions) out << " " << cause << " " << n;
  out << "\n";
  if (a.median_cycles_to_water) {
    std::snprintf(line, sizeof line, "first water: after a median %.1f cycles", *a.median_cycles_to_water);
    out << line;
  } else {
    out << "first water: never";
  }
  out << "; " << a.never_sprayed << " buildings caught fire and never got water\n";
  out << "water: " << a.water_l << " l; by the target's fieryness the cycle before:";
  for (std::size_t f = 0; f < a.water_by_fieryness.size(); ++f)
    if (a.water_by_fieryness[f] > 0) out << " " << f << ": " << a.water_by_fieryness[f];
  out << "; on buildings that burnt out anyway: " << a.water_on_burnt_out_l << " l\n";
  std::int64_t total = 0;
  for (const auto& [status, n] : a.brigade_cycles) total += n;
  out << "brigade-cycles: " << total << ";";
  for (const auto& [status, n] : a.brigade_cycles) {
    std::snprintf(line, sizeof line, " %s %lld (%.1f%%)", status.c_str(), static_cast<long long>(n),
                  total > 0 ? 100.0 * static_cast<double>(n) / static_cast<double>(total) : 0.0);
    out << line;
  }
  if (a.station_knew_share) {
    std::snprintf(line, sizeof line, "\nthe station knew: %.0f%% of the buildings on fire (mean over the cycles with a fire)",
                  100 * *a.station_knew_share);
    out << line;
  }
  out << "\nmessages:";
  if (a.messages.empty()) out << " none";
  for (const auto& [fate, n] : a.messages) out << " " << fate << " " << n;
  out << "\n";
  return out.str();
}

}  // namespace fais::eval
