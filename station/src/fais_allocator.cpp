#include "fais/station/fais_allocator.hpp"

#include <algorithm>

#include "fais/station/sample_allocator.hpp"

namespace fais::station {

std::unique_ptr<MissionAllocator> make_allocator(const MissionConfig& config, AssignmentSolver solve) {
  if (config.team == teams::StationPolicy::kSampleStation) return std::make_unique<SampleAllocator>(config);
  return std::make_unique<FaisAllocator>(std::move(solve));
}

Allocation FaisAllocator::allocate(const MissionPlanner& planner, const std::vector<EntityId>& free,
                                   const std::vector<RoadGraph::Reach>& reach) {
  const MissionConfig& config = planner.config();
  const agent::AgentWorld& beliefs = planner.beliefs();
  const Map& map = planner.world().map;
  const int cycle = beliefs.cycle();
  struct Candidate {
    EntityId building;
    RoadGraph::Node node;
    double value;
  };
  std::vector<Candidate> candidates;
  std::vector<Point> burning;
  for (const EntityId f : beliefs.fires()) burning.push_back(map.building(f)->centroid);
  const Forecast* forecast = planner.forecast();
  for (const EntityId fire : beliefs.fires()) {
    const auto node = planner.graph().node_of(fire);
    if (!node) continue;
    double sum = 0;
    bool reachable = false;
    for (const auto& r : reach) {
      if (r.hops[*node] < 0) continue;
      sum += r.metres[*node];
      reachable = true;
    }
    if (!reachable) continue;  // offered to nobody: outside every domain
    double value = planner.value_of(fire, sum, burning);
    if (forecast != nullptr) {
      if (const auto it = forecast->threatened.find(fire); it != forecast->threatened.end()) {
        value += config.prediction_spread_weight * it->second;
      }
    }
    candidates.push_back({fire, *node, value});
  }
  // Infernos last (ADF's rule, strategies.md 1.1): a fieryness-3 building takes far more water
  // for what it saves; offered only after every younger fire.
  auto inferno = [&](EntityId b) { return config.infernos_last && beliefs.building(b)->fieryness == kInferno; };
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    if (inferno(a.building) != inferno(b.building)) return !inferno(a.building);
    return a.value != b.value ? a.value > b.value : a.building < b.building;
  });
  if (candidates.size() > static_cast<std::size_t>(config.candidates)) candidates.resize(static_cast<std::size_t>(config.candidates));
  Allocation out;
  out.candidates = static_cast<int>(candidates.size());
  if (candidates.empty()) return out;

  // The critical section: the first critical_cycles cycles with a fire known (the paper's
  // start-up, when the first minutes decide whether a fire can still be held).
  // A planner that joined late (a station restarted after a crash) skips it: the start is long past.
  if (!first_fire_cycle_) {
    first_fire_cycle_ = planner.first_sense_cycle().value_or(cycle) <= config.late_join_cycle ? cycle : -config.critical_cycles;
  }
  const int until = cycle + config.mission_cycles;
  if (cycle < *first_fire_cycle_ + config.critical_cycles) {
    out.critical = true;
    for (std::size_t i = 0; i < free.size(); ++i) {
      for (const Candidate& c : candidates) {  // the best one it can reach
        if (reach[i].hops[c.node] < 0) continue;
        out.missions.push_back(agent::Mission{free[i], c.building, kNoEntity, until});
        break;
      }
    }
    return out;
  }

  AssignmentProblem problem;
  problem.brigades = static_cast<int>(free.size());
  for (const EntityId id : free) problem.brigade_keys.push_back(id);
  // A building's need, less the brigades already on a mission to it (a switch, measured in the
  // README: without it every cycle's free brigades fill each need again).
  std::map<EntityId, int> holders;
  if (config.need_counts_missions) {
    for (const auto& [id, m] : planner.missions()) ++holders[m.target];
  }
  for (const Candidate& c : candidates) {
    problem.need.push_back(std::max(0, planner.need_of(c.building) - holders[c.building]));
    problem.building_keys.push_back(c.building);
  }
  for (std::size_t i = 0; i < free.size(); ++i) {
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      const auto node = candidates[j].node;
      if (reach[i].hops[node] < 0 || problem.need[j] == 0) continue;
      problem.pairs.push_back({static_cast<int>(i), static_cast<int>(j), reach[i].metres[node]});
    }
  }
  out.assignment = solve_(problem);
  // Most valuable first: the order the budget cuts.
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    for (std::size_t i = 0; i < free.size(); ++i) {
      if (out.assignment->building_of[i] == static_cast<int>(j)) {
        out.missions.push_back(agent::Mission{free[i], candidates[j].building, kNoEntity, until});
      }
    }
  }
  return out;
}

}  // namespace fais::station
