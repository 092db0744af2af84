#pragma once
// The FAIS fire station (paper, section 5), DDS-free: each cycle a Sense goes in and the missions
// to say come out. It builds its world model from its own senses and the brigades' feedback
// (agent::AgentWorld: fire reports, closed roads, each brigade's state), never ground truth, and
// plans over it with the mission planner (mission_planner.hpp: missions ending, free brigades,
// domains, the team's allocation, traffic control). What only the station has: the prediction
// module (issue 14: the FANN forecast of each building believed burning, fed to the planner's
// value and need) and the Ipopt LP as the assignment's solver (lp_assigner.hpp).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/agent/road_knowledge.hpp"
#include "fais/core/config.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/predict/features.hpp"
#include "fais/predict/network.hpp"
#include "fais/station/lp_assigner.hpp"
#include "fais/station/mission_planner.hpp"

namespace fais::station {

/// The planner's settings and the station's own.
struct StationConfig : MissionConfig {
  /// station.prediction: the FANN forecast feeds the assignment. Off since issue 27: on the
  /// rcr2019 suite's tuning seeds it left more damage than none (0.1926 against 0.1906), and
  /// weighed 20 times more, more still (0.2007); on the shipped maps it changed kobe only, for the
  /// worse (README, "Prediction").
  bool prediction = false;
  /// station.prediction.networks: ./fais train's folder, relative to the station's config file.
  std::string prediction_networks = "../predict/networks";
  LpOptions lp;
  /// From the map's config (fire keys) and the station's config file (`station.*` keys).
  static StationConfig from(const Config& map_config, const Config& station_config);
};

/// Switches modules off by name (the --without options): "traffic", "critical", "prediction".
/// InputError for another name.
void switch_off(StationConfig& config, const std::vector<std::string>& modules);

/// What the station did in one cycle, for its log and report.
using StationCycle = PlanCycle;

class Station {
public:
  /// `world` and `graph` (of world.map) must outlive the station.
  Station(const World& world, const RoadGraph& graph, EntityId me, StationConfig config = {});
  Station(const Station&) = delete;
  Station& operator=(const Station&) = delete;

  /// The prediction module (issue 14): from now on each cycle's forecast feeds the assignment
  /// (a burning building's need from its predicted water). Null: no prediction. `radiation`: the
  /// map's radiation table (predict::radiation_of), one of the networks' inputs; the networks were
  /// trained with it, so a real run passes it (empty only in tests of the plumbing).
  void set_predictor(std::shared_ptr<const predict::Predictor> predictor, predict::Radiation radiation = {});

  /// One cycle: the new missions, most valuable first.
  std::vector<agent::Mission> think(const agent::Sense& sense);
  /// Only what think() learns: the sense folded in, ended missions ended; nothing assigned.
  void observe(const agent::Sense& sense);
  /// Missions that could not be said this cycle (over the budget): their brigades stay free.
  void unsent(const std::vector<agent::Mission>& missions) { planner_.unsent(missions); }

  const agent::AgentWorld& beliefs() const { return beliefs_; }
  const StationCycle& last_cycle() const { return last_; }
  /// The missions the station believes running, by brigade.
  const std::map<EntityId, agent::Mission>& missions() const { return planner_.missions(); }
  /// Free brigades at the current cycle, by id.
  std::vector<EntityId> free_brigades() const { return planner_.free_brigades(); }
  /// V(b) at the current beliefs for a building, with no forecast term.
  double value_of(EntityId building, double distance_sum_m) const { return planner_.value_of(building, distance_sum_m, {}); }
  /// need(b) at the current beliefs.
  int need_of(EntityId building) const { return planner_.need_of(building); }

private:
  /// The prediction step: knowledge from this cycle's beliefs, the water forecast of every
  /// building believed burning, and the count of its neighbours about to ignite.
  void forecast();

  const World& world_;
  StationConfig config_;
  agent::AgentWorld beliefs_;
  agent::RoadKnowledge roads_;
  LpAssigner lp_;
  MissionPlanner planner_;
  std::shared_ptr<const predict::Predictor> predictor_;
  std::optional<predict::Layout> layout_;  ///< built with the predictor
  predict::Knowledge known_;               ///< every building's last two reports, for its features
  Forecast forecast_;
  StationCycle last_;
};

}  // namespace fais::station
