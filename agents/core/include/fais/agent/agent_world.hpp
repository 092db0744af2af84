#pragma once
// An agent's world model (issue 12): the static map, plus what this agent has seen in its own
// senses and heard from the others, never ground truth. Brigades and the station build it the same
// way, so that agents that know the same decide the same (the station-less assignment relies on
// that). DDS-free: the node turns each kernel/sense sample into a Sense.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "fais/agent/codec.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"

namespace fais::agent {

/// An agent's body as the kernel reports it (AgentState).
struct BodyState {
  EntityId id = kNoEntity;
  AgentKind kind = AgentKind::kFireBrigade;
  EntityId position = kNoEntity;
  Point location{};
  int hp = 10000;
  int damage = 0;
  int buriedness = 0;
  int water_l = 0;
};

struct SeenBuilding {
  EntityId id = kNoEntity;
  int fieryness = 0;
  double temperature_c = 0;
};

/// A closed road the agent sees (the kernel reports a whole road closed, traffic.hpp).
struct SeenBlockade {
  EntityId id = kNoEntity;
  EntityId road = kNoEntity;
};

struct HeardMessage {
  EntityId from = kNoEntity;
  int channel = 0;
  std::vector<std::uint8_t> payload;
};

/// One cycle's perception (kernel/sense).
struct Sense {
  int cycle = 0;
  BodyState self;
  std::vector<SeenBuilding> buildings;
  std::vector<SeenBlockade> blockades;
  std::vector<BodyState> agents;
  std::vector<HeardMessage> heard;
};

/// What the agent believes of one building.
struct BuildingBelief {
  int fieryness = 0;
  double temperature_c = 0;
  int seen_cycle = -1;           ///< when it was seen (by this agent or a reporter); -1: never
  bool seen_by_me = false;       ///< the last news came from this agent's own eyes
  int heard_cycle = -1;          ///< the last cycle another agent's report of it was heard; -1: never
};

/// What the agent believes of one road.
struct RoadBelief {
  RoadState state = RoadState::kOpen;
  int seen_cycle = -1;
};

class AgentWorld {
public:
  /// `world` must outlive this object.
  AgentWorld(const World& world, EntityId me);

  /// Folds in a sense: its own state, what it sees (newer than what it knew), and every message
  /// heard that decodes; a message that does not is counted and dropped.
  void update(const Sense& sense);
  /// Folds in records from any source (heard, or the agent's own, for tests).
  void apply(const Record& record, EntityId from);

  int cycle() const { return cycle_; }
  const BodyState& self() const { return self_; }
  const World& world() const { return world_; }
  /// Beliefs about buildings it has news of (seen or heard), by id.
  const std::map<EntityId, BuildingBelief>& buildings() const { return buildings_; }
  const BuildingBelief* building(EntityId id) const;
  const std::map<EntityId, RoadBelief>& roads() const { return roads_; }
  /// Buildings believed burning (fieryness 1-3), by id.
  const std::vector<EntityId>& fires() const;
  /// Other agents' last reported state, by id.
  const std::map<EntityId, AgentReport>& agents() const { return agents_; }
  /// Missions heard for this agent, the latest last.
  const std::optional<Mission>& mission() const { return mission_; }

  /// What this agent saw this cycle that is news (for its feedback to the station): buildings
  /// whose fieryness changed, roads whose state changed.
  const std::vector<Record>& news() const { return news_; }

  /// The last cycle a message from one of the scenario's fire stations decoded; -1: never. A
  /// brigade that has not heard its station lately assigns itself (the station-less mode).
  int station_heard_cycle() const { return station_heard_cycle_; }

  std::size_t messages_decoded() const { return decoded_; }
  std::size_t messages_dropped() const { return dropped_; }

private:
  const World& world_;
  EntityId me_;
  int cycle_ = 0;
  BodyState self_;
  std::map<EntityId, BuildingBelief> buildings_;
  mutable std::vector<EntityId> fires_;  ///< fires() of buildings_, listed again when stale
  mutable bool fires_stale_ = true;
  std::map<EntityId, RoadBelief> roads_;
  std::map<EntityId, AgentReport> agents_;
  std::optional<Mission> mission_;
  std::vector<Record> news_;
  std::size_t decoded_ = 0;
  std::size_t dropped_ = 0;
  std::set<EntityId> stations_;
  int station_heard_cycle_ = -1;
};

}  // namespace fais::agent
