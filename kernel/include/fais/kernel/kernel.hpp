#pragma once
// The kernel's core: the world's clock and rules, with no DDS (the node binds it to topics).
// One cycle follows the RoboCup Rescue server's timestep (rcrs-model.md 3.1):
//   begin_cycle()  ++cycle; last cycle's messages are delivered; one sense per agent (LOS);
//   submit()       every command goes through the filters, in the server's order: unknown
//                  agent, wrong writer, wrong cycle, frozen (cycle < ignoreuntil), dead, a second
//                  command this cycle; then the action's own checks (path, channel, subscription);
//   sim_commands() what the simulators get: accepted extinguish actions and where brigades are;
//   end_cycle()    simulator updates merged; moves run through traffic; damage; speech through
//                  the comms model; score; every row into the run record.
// Owned by one thread (the node's step thread). Deterministic from the seed: everything that
// depends on arrival order (commands, speech) is processed in agent-id order.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"
#include "fais/kernel/agent_health.hpp"
#include "fais/kernel/comms_model.hpp"
#include "fais/kernel/kernel_config.hpp"
#include "fais/kernel/line_of_sight.hpp"
#include "fais/kernel/score.hpp"
#include "fais/kernel/traffic.hpp"

namespace fais::kernel {

class RunRecord;

enum class Action { kNone, kRest, kMove, kExtinguish };

/// One agent's command for one cycle, in core terms (the node converts from the wire).
struct Command {
  EntityId agent = kNoEntity;
  int cycle = 0;
  Action action = Action::kNone;
  std::vector<EntityId> path;        ///< kMove
  std::optional<Point> destination;  ///< kMove; none = the last area's centroid
  EntityId target = kNoEntity;       ///< kExtinguish
  int water_l = 0;                   ///< kExtinguish
  struct Say {
    int channel = 0;
    std::vector<std::uint8_t> payload;
  };
  std::vector<Say> say;
  std::optional<std::vector<int>> subscribe;  ///< a new subscription set
};

/// An agent in the kernel's world.
struct AgentBody {
  EntityId id = kNoEntity;
  AgentKind kind = AgentKind::kFireBrigade;
  EntityId area = kNoEntity;
  Point location;
  Health health;
  int water_l = 0;
  int travelled_mm = 0;
  std::string status = "waiting";  ///< waiting, idle, moving, stopped, extinguishing, resting, dead
  bool centre() const { return kind == AgentKind::kFireStation; }
};

struct BuildingView {
  EntityId id = kNoEntity;
  Fieryness fieryness = 0;
  double temperature_c = 0;
};

struct Heard {
  EntityId from = kNoEntity;
  int channel = 0;
  std::vector<std::uint8_t> payload;
};

/// What one agent perceives at the start of a cycle (rcrs-model.md 3.4).
struct Sense {
  int cycle = 0;
  AgentBody self;
  std::vector<BuildingView> buildings;     ///< visible buildings
  std::vector<EntityId> closed_roads;      ///< visible roads that are closed
  std::vector<AgentBody> agents;           ///< other agents seen (HP and damage rounded)
  std::vector<Heard> heard;                ///< messages of the previous cycle
};

/// The answer to one command.
struct Verdict {
  bool accepted = false;
  std::string reason;  ///< why not
};

/// A change a simulator reports for a building.
struct BuildingUpdate {
  EntityId id = kNoEntity;
  Fieryness fieryness = 0;
  double temperature_c = 0;
};

/// A simulator's verdict on one extinguish action (the fire simulator checks them).
struct ExtinguishCheck {
  EntityId agent = kNoEntity;
  EntityId target = kNoEntity;
  int water_l = 0;
  bool accepted = false;
  std::string reason;
};

/// A building that caught fire, as the fire simulator reports it (it runs the ignition simulator).
struct IgnitionReport {
  int cycle = 0;                 ///< when it caught fire; 0 for the scenario's fires
  EntityId building = kNoEntity;
  std::string cause;             ///< "scenario", "random", "gas_station" or "spread"
  EntityId source = kNoEntity;   ///< the exploding gas station, for "gas_station"
};

/// Everything the simulators report for one cycle, merged.
struct SimulatorUpdates {
  std::vector<BuildingUpdate> buildings;
  std::map<EntityId, int> water_l;  ///< brigades whose tank changed
  std::vector<ExtinguishCheck> extinguish;
  std::vector<IgnitionReport> ignitions;
};

/// What the simulators get for one cycle.
struct SimulatorCommands {
  struct Extinguish {
    EntityId agent, target;
    int water_l;
  };
  std::vector<Extinguish> extinguish;
  std::vector<AgentBody> brigades;  ///< where every brigade stands (refills depend on it)
};

/// Per-phase wall times of a cycle, for the record (ms).
struct PhaseTimes {
  double sense_ms = 0, commands_ms = 0, simulators_ms = 0, merge_ms = 0, total_ms = 0;
};

struct CycleReport {
  int cycle = 0;
  CycleScore score;
  std::vector<BuildingView> changed_buildings;
  std::vector<AgentBody> agents;  ///< every agent after the cycle
  int answered = 0, idle = 0, late = 0;
  int messages_delivered = 0, messages_dropped = 0;
};

/// fais.traffic.closures: "<road>@<open cycle> ...": roads closed from the start until a cycle
/// (the stand-in for police work). Throws InputError naming file, line and item.
std::vector<RoadClosure> parse_closures(const Config& config);

class Kernel {
public:
  /// `record` may be null (benchmarks); it must outlive the kernel.
  Kernel(const World& world, const Config& config, const KernelConfig& kernel_config, std::uint64_t seed,
         std::vector<RoadClosure> closures, RunRecord* record);
  ~Kernel();

  // ---- handshake (rcrs-model.md 3.2) ----
  struct Connected {
    bool accepted = false;
    EntityId agent = kNoEntity;
    std::string reason;
  };
  /// Gives `controller` (a process identity) an agent of `kind`: `wanted` if free or already its
  /// own (a restarted process takes its entity back), else the lowest free id of that kind.
  Connected connect(AgentKind kind, EntityId wanted, const std::string& controller);
  /// The process `controller` is gone: its agents are free again and not waited for.
  void controller_lost(const std::string& controller);
  /// Scenario agents no process controls.
  std::vector<EntityId> uncontrolled() const;
  /// The process controlling `agent`, or nullptr if none does.
  const std::string* controller_of(EntityId agent) const {
    auto it = controller_.find(agent);
    return it == controller_.end() ? nullptr : &it->second;
  }
  bool is_controlled(EntityId agent) const;

  // ---- the cycle ----
  int cycle() const { return cycle_; }
  int last_cycle() const { return config_.timesteps; }
  bool finished() const { return cycle_ >= config_.timesteps; }
  /// Starts the next cycle and returns one sense per controlled agent, by agent id.
  std::vector<Sense> begin_cycle();
  /// Checks and takes one command; every command is recorded with its verdict. `late`: it
  /// arrived after the cycle's deadline (dropped, counted).
  Verdict submit(const Command& command, const std::string& controller, bool late = false);
  /// Every controlled, living agent has a command in for this cycle.
  bool all_answered() const;
  /// Agents that have answered this cycle so far (frozen ones included).
  std::size_t answers() const { return answered_.size() + frozen_answered_.size(); }
  SimulatorCommands simulator_commands() const;
  /// Ends the cycle: merges `updates`, moves, damage, speech, score, record.
  CycleReport end_cycle(const SimulatorUpdates& updates, const PhaseTimes& times);

  const std::vector<AgentBody>& agents() const { return agents_; }
  const AgentBody* agent(EntityId id) const;
  const World& world() const { return world_; }
  /// Counts of rejected commands by reason, over the run.
  const std::map<std::string, int>& rejections() const { return rejections_; }
  /// Record an event (joins, leaves, timeouts) in the open cycle or cycle 0.
  void record_event(const std::string& kind, EntityId subject, const std::string& detail);

private:
  AgentBody* find(EntityId id);
  Verdict check(const Command& command, const std::string& controller, bool late);
  void record_command(const Command& command, const std::string& controller, const Verdict& verdict);

  const World& world_;
  KernelConfig config_;
  LineOfSight sight_;
  CommsModel comms_;
  Traffic traffic_;
  HealthConfig health_config_;
  ScoreConfig score_config_;
  RunRecord* record_;
  std::mt19937_64 rng_;  ///< damage draws

  int cycle_ = 0;
  std::vector<AgentBody> agents_;  ///< by id
  std::map<EntityId, std::string> controller_;  ///< agent -> process
  std::set<EntityId> was_controlled_;
  std::map<EntityId, std::size_t> building_index_;  ///< id -> index in world.map.buildings
  std::map<EntityId, EntityId> stopped_by_;  ///< agent -> closed road that stopped it last cycle
  std::vector<Fieryness> fieryness_;  ///< indexed like world.map.buildings
  std::vector<double> temperature_;
  std::set<EntityId> refuges_;
  std::map<EntityId, Command> commands_;  ///< accepted this cycle, by agent
  std::set<EntityId> answered_;
  std::set<EntityId> frozen_answered_;  ///< answered while frozen: not waited for in lockstep
  int late_ = 0;
  std::map<EntityId, std::vector<Heard>> inbox_;  ///< delivered at the next begin_cycle
  std::map<std::string, int> rejections_;
};

}  // namespace fais::kernel
