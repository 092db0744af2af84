#pragma once
// The FAIS fire station (paper, section 5), DDS-free: each cycle a Sense goes in and the missions
// to say come out. It builds its world model from its own senses and the brigades' feedback
// (agent::AgentWorld: fire reports, closed roads, each brigade's state), never ground truth.
//   1. Missions end: their time ran out, or their building is believed out (the brigade drops it
//      too: its target-out rule), and the brigade is free again.
//   2. Free brigades: heard from lately, not refilling nor hurt, water for a useful shot, no mission.
//   3. Domains: one BFS per free brigade over the roads the station believes open (agent domain).
//   4. Value: V(b) of every building believed burning (valuation.hpp, hull.hpp).
//   5. Traffic control (the paper's figure 5): a brigade on its way to a fire (its mission's, or
//      the target it reported: free brigades with no building left to assign go to fires of their
//      own choosing and jam there as much) that has not moved for jam_cycles within
//      traffic_near_m of it is jammed: the station advises it to stand in an unburnt building
//      next to the target, within range, that it can reach, instead of the road; the advice is a
//      mission.
//   6. Critical section (the first critical_cycles): every free brigade to the best building it
//      can reach. After it: the candidates (the most valuable buildings) go to the free brigades
//      as the Ipopt assignment (assignment.hpp), each building at most its need.
// B2 Sample-Station (strategies.md 1.1, 1.7) is the same station with step 4-5 replaced: each
// reported fire, by id, to the nearest free brigade, one per building, and a brigade is free again
// only after a full refill.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/agent/road_knowledge.hpp"
#include "fais/core/config.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/predict/features.hpp"
#include "fais/predict/network.hpp"
#include "fais/station/assignment.hpp"
#include "fais/teams/teams.hpp"
#include "fais/station/valuation.hpp"

namespace fais::station {

struct StationConfig {
  /// Which allocator it runs: the FAIS station's or B2's (teams.hpp; kNone acts as kFais).
  teams::StationPolicy team = teams::StationPolicy::kFais;
  ValuationConfig value;
  int candidates = 20;         ///< the most valuable buildings offered to the assignment
  int mission_cycles = 10;     ///< a mission's time; after it the brigade is free
  int critical_cycles = 3;     ///< the critical section: the first cycles with fires known
  int report_max_age = 10;     ///< a brigade not heard from for longer is not counted free
  /// A building's need: one brigade per this much floor area (m^2), times 1, 1.5, 2 for
  /// fieryness 1, 2, 3, between 1 and need_max (the prediction issue replaces it with water need).
  double need_area_m2 = 1000;
  int need_max = 4;
  bool need_counts_missions = false;
  bool prediction = true;  ///< station.prediction: the FANN forecast feeds the assignment
  /// station.prediction.networks: ./fais train's folder, relative to the station's config file.
  std::string prediction_networks = "../predict/networks";
  /// station.prediction.water-need: a burning building's need in tanks of its predicted water
  /// (else from its floor area and fieryness). Off: measured, README "Prediction".
  bool prediction_water_need = false;
  /// station.prediction.spread-weight: V(b) gains this for each neighbour of b (within 40 m) the
  /// network expects to ignite within 3 cycles: the fire front that is about to move.
  double prediction_spread_weight = 1.0;
  int useful_shot_l = 333;     ///< less water than this: the brigade is refilling, not free
  int tank_max_l = 15000;      ///< B2: free again after a full refill
  int extinguish_range_mm = 50000;  ///< fire.extinguish.max-distance: where a stand must be
  bool traffic = true;         ///< traffic control on
  bool infernos_last = false;  ///< candidates: fieryness 3 after every younger fire
  int jam_cycles = 3;          ///< cycles without moving that make a jam
  double traffic_near_m = 100; ///< how near its target a jam must be to be the target's traffic
  LpOptions lp;
  /// Solve the assignment with the exact min-cost flow alone (the same optimum, ~20x faster):
  /// what each brigade runs when it assigns itself without a station.
  bool exact_only = false;
  /// From the map's config (fire keys) and the station's config file (`station.*` keys).
  static StationConfig from(const Config& map_config, const Config& station_config);
};

/// Switches modules off by name (the --without options): "traffic", "critical". InputError for
/// another name.
void switch_off(StationConfig& config, const std::vector<std::string>& modules);

/// What the station did in one cycle, for its log and report.
struct StationCycle {
  int cycle = 0;
  int fires = 0;         ///< buildings believed burning
  int free = 0;          ///< free brigades
  int candidates = 0;
  int missions = 0;      ///< new missions
  int advised = 0;       ///< of them, traffic control's new standing places
  bool critical = false;
  int predicted_ignitions = -1;  ///< buildings near known fires the network expects to burn within 3 cycles; -1: no prediction
  Assignment assignment;  ///< the last solve (after the critical section)
  double think_ms = 0;
};

class Station {
public:
  /// `world` and `graph` (of world.map) must outlive the station.
  Station(const World& world, const RoadGraph& graph, EntityId me, StationConfig config = {});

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
  void unsent(const std::vector<agent::Mission>& missions);

  const agent::AgentWorld& beliefs() const { return beliefs_; }
  const StationCycle& last_cycle() const { return last_; }
  /// The missions the station believes running, by brigade.
  const std::map<EntityId, agent::Mission>& missions() const { return missions_; }
  /// Free brigades at the current cycle, by id.
  std::vector<EntityId> free_brigades() const;
  /// V(b) at the current beliefs for every building believed burning, with no brigade distances.
  double value_of(EntityId building, double distance_sum_m) const;
  /// need(b) at the current beliefs.
  int need_of(EntityId building) const;

private:
  struct BrigadeView {
    EntityId position = kNoEntity;
    int water_l = 0;
    int damage = 0;
    agent::Activity activity = agent::Activity::kIdle;
    EntityId target = kNoEntity;  ///< the building it said it works on
    int heard_cycle = -1;
  };
  /// What the station knows of each brigade now: its feedback, else where the scenario put it.
  /// Computed once per cycle (observe), used by every step after.
  std::map<EntityId, BrigadeView> know_brigades() const;
  /// V(b) with the centroids of every building believed burning given (computed once per cycle).
  double value_of(EntityId building, double distance_sum_m, const std::vector<Point>& burning) const;
  void end_missions();
  /// The prediction step: knowledge from this cycle's beliefs, the water forecast of every
  /// building believed burning, and the count of its neighbours about to ignite.
  void forecast();
  std::vector<agent::Mission> control_traffic();
  std::vector<agent::Mission> assign_fais(const std::vector<EntityId>& free);
  std::vector<agent::Mission> assign_sample(const std::vector<EntityId>& free);
  agent::Mission mission_for(EntityId brigade, EntityId building, int until_cycle);

  const World& world_;
  const RoadGraph& graph_;
  EntityId me_;
  StationConfig config_;
  agent::AgentWorld beliefs_;
  agent::RoadKnowledge roads_;
  Neighbourhood near_;
  LpAssigner lp_;
  std::shared_ptr<const predict::Predictor> predictor_;
  std::optional<predict::Layout> layout_;  ///< built with the predictor
  predict::Knowledge known_;               ///< every building's last two reports, for its features
  std::map<EntityId, double> predicted_water_l_;  ///< this cycle's forecast for buildings believed burning
  std::map<EntityId, int> threatened_;            ///< per building believed burning: its neighbours likely to ignite
  int predicted_ignitions_ = -1;                  ///< buildings near known fires likely to ignite; -1: no predictor
  std::map<EntityId, agent::Mission> missions_;
  std::set<EntityId> refilling_;  ///< B2: brigades free again only when full
  std::map<EntityId, EntityId> start_of_;  ///< brigade -> where the scenario put it
  std::vector<EntityId> brigade_ids_;
  std::optional<int> first_fire_cycle_;  ///< the critical section counts from it
  std::optional<int> first_sense_cycle_;
  struct Track {
    EntityId position = kNoEntity;
    int since_cycle = 0;   ///< the first report of it there, trying to move
    int heard_cycle = -1;  ///< its last report
  };
  std::map<EntityId, Track> tracks_;  ///< brigades' last positions, for traffic control
  std::map<EntityId, BrigadeView> brigades_;  ///< know_brigades() of the current cycle
  StationCycle last_;
};

}  // namespace fais::station
