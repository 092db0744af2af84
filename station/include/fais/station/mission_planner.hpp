#pragma once
// The FAIS station's thinking (paper, section 5) over a world model it is given, DDS-free and
// light: no Ipopt (the solver is handed in), no FANN (the forecast is handed in), no world model
// of its own. The station process runs one over its beliefs (station.hpp); a FAIS brigade that
// hears no station runs one over its own (brigade.hpp), so brigades that know the same agree.
// Each cycle, after the beliefs took the cycle's sense:
//   1. Missions end: their time ran out, or their building is believed out (the brigade drops it
//      too: its target-out rule), and the brigade is free again.
//   2. Free brigades: heard from lately, not refilling nor hurt, water for a useful shot, no mission.
//   3. Domains: one BFS per free brigade over the roads the beliefs hold open (agent domain).
//   4. Allocation (MissionAllocator): FAIS's (fais_allocator.hpp: the value V(b), the critical
//      section, the assignment), or B2's nearest free brigade (sample_allocator.hpp).
//   5. Traffic control (the paper's figure 5; FAIS only): a brigade on its way to a fire (its
//      mission's, or the target it reported: free brigades with no building left to assign go to
//      fires of their own choosing and jam there as much) that has not moved for jam_cycles
//      within traffic_near_m of it is jammed: it is advised to stand in an unburnt building next
//      to the target, within range, that it can reach, instead of the road; the advice is a
//      mission.

#include <array>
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
#include "fais/station/assignment.hpp"
#include "fais/station/valuation.hpp"
#include "fais/teams/teams.hpp"

namespace fais::station {

/// The planner's settings: `station.*` keys of the station's config file (station/station.cfg
/// lists each with its default) and the map's fire keys.
struct MissionConfig {
  /// Which allocator it runs: the FAIS station's or B2's (teams.hpp; kNone acts as kFais).
  teams::StationPolicy team = teams::StationPolicy::kFais;
  ValuationConfig value;
  int candidates = 20;         ///< the most valuable buildings offered to the assignment
  int mission_cycles = 5;      ///< a mission's time; after it the brigade is free (10 before issue 27)
  int critical_cycles = 3;     ///< the critical section: the first cycles with fires known
  int report_max_age = 10;     ///< a brigade not heard from for longer is not counted free
  /// A building's need: one brigade per this much floor area (m^2), times need_factor[f - 1] for
  /// fieryness f (a fire that grew takes more water: rcrs-model.md 1.10), between 1 and need_max.
  double need_area_m2 = 1000;
  std::array<double, 3> need_factor = {1.0, 1.5, 2.0};
  int need_max = 4;
  bool need_counts_missions = false;
  /// station.mission-resay: say a mission in force again when its brigade, heard since, works on
  /// another building and is not refilling (the radio lost it: a channel's own failures, or
  /// noise). After the new missions, so the budget cuts these first.
  bool resay = false;
  /// station.prediction.water-need: a burning building's need in tanks of its predicted water
  /// (else from its floor area and fieryness). Off: measured, README "Prediction".
  bool prediction_water_need = false;
  /// station.prediction.spread-weight: V(b) gains this for each neighbour of b (within 40 m) the
  /// network expects to ignite within 3 cycles: the fire front that is about to move.
  double prediction_spread_weight = 1.0;
  /// Less water than this: the brigade is refilling, not free. The brigades' own threshold
  /// (urges.hpp useful_shot), one home: useful_shot_of.
  int useful_shot_l = 333;
  int tank_max_l = 15000;      ///< B2: free again after a full refill
  int extinguish_range_mm = 50000;  ///< fire.extinguish.max-distance: where a stand must be
  bool traffic = true;         ///< traffic control on
  bool infernos_last = false;  ///< candidates: fieryness 3 after every younger fire
  int jam_cycles = 3;          ///< cycles without moving that make a jam
  double traffic_near_m = 100; ///< how near its target a jam must be to be the target's traffic
  /// A station whose first sense came after this cycle is a restart: no critical section.
  int late_join_cycle = 5;
  /// From the map's config (fire keys) and the station's config file (`station.*` keys).
  static MissionConfig from(const Config& map_config, const Config& station_config);
};

/// The least water worth a trip to a fire: a third of what a brigade may spray in a cycle
/// (fire.extinguish.max-sum), at least 1 l. The brigades' water urge and the planner's free
/// brigades read this one value.
int useful_shot_of(const Config& map_config);

/// Switches the planner's modules off by name (the --without options): "traffic", "critical".
/// InputError for another name (the station's own "prediction" is its switch_off's).
void switch_off(MissionConfig& config, const std::vector<std::string>& modules);

/// What the prediction module expects this cycle (the station's forecast, station.hpp), for
/// the valuation and the need.
struct Forecast {
  std::map<EntityId, double> water_l;  ///< per building believed burning: its predicted water
  std::map<EntityId, int> threatened;  ///< per building believed burning: neighbours likely to ignite
  int ignitions = -1;                  ///< buildings near known fires likely to ignite; -1: none made
};

/// What the planner knows of one brigade now: its feedback, else where the scenario put it.
struct BrigadeView {
  EntityId position = kNoEntity;
  int water_l = 0;
  int damage = 0;
  agent::Activity activity = agent::Activity::kIdle;
  EntityId target = kNoEntity;  ///< the building it said it works on
  int heard_cycle = -1;
};

/// What the planner did in one cycle, for the log and report.
struct PlanCycle {
  int cycle = 0;
  int fires = 0;         ///< buildings believed burning
  int free = 0;          ///< free brigades
  int candidates = 0;
  int missions = 0;      ///< new missions
  int advised = 0;       ///< of them, traffic control's new standing places
  int resaid = 0;        ///< missions in force said again (station.mission-resay)
  bool critical = false;
  int predicted_ignitions = -1;  ///< the forecast's; -1: no prediction
  Assignment assignment;  ///< the last solve (after the critical section)
  double think_ms = 0;
};

/// One cycle's allocation.
struct Allocation {
  std::vector<agent::Mission> missions;  ///< most valuable first: the order the budget cuts
  int candidates = 0;
  bool critical = false;
  std::optional<Assignment> assignment;  ///< the solve, when there was one
};

class MissionPlanner;

/// The allocation step: free brigades to buildings believed burning.
class MissionAllocator {
public:
  virtual ~MissionAllocator() = default;
  /// `reach[i]`: free[i]'s domain, answered at the nodes of the known fires only (the search
  /// stops there: RoadGraph::bfs_reach_until). The planner records the missions returned.
  virtual Allocation allocate(const MissionPlanner& planner, const std::vector<EntityId>& free,
                              const std::vector<RoadGraph::Reach>& reach) = 0;
  /// The brigades' news of this cycle, before the free ones are counted.
  virtual void observe(const std::map<EntityId, BrigadeView>& brigades) { (void)brigades; }
  /// Not free whatever it says (B2: refilling until full).
  virtual bool holds(EntityId brigade) const {
    (void)brigade;
    return false;
  }
  /// Traffic control runs after it (FAIS's; B2 has none).
  virtual bool controls_traffic() const { return true; }
};

/// The team's allocator (teams.hpp); `solve` for FAIS's assignment.
std::unique_ptr<MissionAllocator> make_allocator(const MissionConfig& config, AssignmentSolver solve);

class MissionPlanner {
public:
  /// Everything given must outlive the planner; `beliefs` and `roads` are the owner's world
  /// model, updated by it before each observe(). `me`: the agent planning (a brigade knows its
  /// own state first hand). `solve`: the assignment's solver (default: the exact min-cost flow).
  MissionPlanner(const World& world, const RoadGraph& graph, const agent::AgentWorld& beliefs,
                 const agent::RoadKnowledge& roads, EntityId me, MissionConfig config, AssignmentSolver solve = {});
  ~MissionPlanner();
  MissionPlanner(const MissionPlanner&) = delete;
  MissionPlanner& operator=(const MissionPlanner&) = delete;

  /// What the beliefs hold now: each brigade's state, missions ended, jams tracked. `forecast`
  /// (may be null: no prediction) must live until plan().
  void observe(const Forecast* forecast = nullptr);
  /// The new missions of this cycle, most valuable first (after observe()).
  std::vector<agent::Mission> plan();
  /// Missions that could not be said this cycle (over the budget): their brigades stay free.
  void unsent(const std::vector<agent::Mission>& missions);

  const PlanCycle& last_cycle() const { return last_; }
  /// The missions believed running, by brigade.
  const std::map<EntityId, agent::Mission>& missions() const { return missions_; }
  /// Free brigades at the current cycle, by id.
  std::vector<EntityId> free_brigades() const;
  /// V(b) at the current beliefs (equation 1; the forecast's spread term is the allocator's), with the centroids of every building believed burning given
  /// (computed once per cycle; empty: computed here).
  double value_of(EntityId building, double distance_sum_m, const std::vector<Point>& burning) const;
  /// need(b) at the current beliefs and forecast.
  int need_of(EntityId building) const;

  // For the allocators.
  const World& world() const { return world_; }
  const RoadGraph& graph() const { return graph_; }
  const agent::AgentWorld& beliefs() const { return beliefs_; }
  const MissionConfig& config() const { return config_; }
  const Forecast* forecast() const { return forecast_; }
  const std::map<EntityId, BrigadeView>& brigades() const { return brigades_; }
  /// The cycle of the first sense: a planner that started late (a restarted station) is no
  /// longer at the start.
  std::optional<int> first_sense_cycle() const { return first_sense_cycle_; }

private:
  std::map<EntityId, BrigadeView> know_brigades() const;
  void end_missions();
  std::vector<agent::Mission> control_traffic(const RoadGraph::ArcMask& closures);

  const World& world_;
  const RoadGraph& graph_;
  const agent::AgentWorld& beliefs_;
  const agent::RoadKnowledge& roads_;
  EntityId me_;
  MissionConfig config_;
  Neighbourhood near_;
  std::unique_ptr<MissionAllocator> allocator_;
  const Forecast* forecast_ = nullptr;
  std::map<EntityId, agent::Mission> missions_;
  /// When each mission in force was last said, and how often again (station.mission-resay).
  struct Said {
    int cycle = -1;
    int resays = 0;
  };
  static constexpr int kMaxResays = 2;
  std::map<EntityId, Said> said_;
  std::map<EntityId, Said> resaid_;  ///< brigades this cycle's plan says again, with what said_ held before
  std::map<EntityId, EntityId> start_of_;  ///< brigade -> where the scenario put it
  std::vector<EntityId> brigade_ids_;
  std::optional<int> first_sense_cycle_;
  struct Track {
    EntityId position = kNoEntity;
    int since_cycle = 0;   ///< the first report of it there, trying to move
    int heard_cycle = -1;  ///< its last report
  };
  std::map<EntityId, Track> tracks_;  ///< brigades' last positions, for traffic control
  std::map<EntityId, BrigadeView> brigades_;  ///< know_brigades() of the current cycle
  PlanCycle last_;
};

}  // namespace fais::station
