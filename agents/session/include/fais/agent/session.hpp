#pragma once
// What every agent process does over DDS, whatever its strategy (scripted agents, FAIS brigades,
// the station): start as a fork server's child or on its own, get and check the map, join the
// kernel as an agent, read its own senses (kernel/sense in its partition), send its commands, and
// notice when the kernel has gone.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/road_graph.hpp"
#include "fais/core/world.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/node_flags.hpp"

namespace fais::agent {

/// What a fork server loaded for every agent it forks (fais/process/fork_server.hpp).
struct Preloaded {
  World world;
  std::uint64_t digest = 0;
  /// The road graph of `world`, built before the fork: a child that built its own wrote ~75
  /// fresh pages (kobe), a page fault each (issue 11).
  std::optional<RoadGraph> graph;
};

/// The road graph of `world`: the preloaded one when forked (it must be of the same world), else
/// built here.
inline RoadGraph take_road_graph(Preloaded* preloaded, const World& world) {
  if (preloaded != nullptr && preloaded->graph) return std::move(*preloaded->graph);
  return RoadGraph(world.map);
}

/// The digest a forked agent's join checks against the kernel's connect reply (its participant
/// announces to the kernel only: ParticipantOptions::kernel_only); none for an exec'd agent, which
/// receives the map from the gis.
inline std::optional<std::uint64_t> digest_to_check(const Preloaded* preloaded) {
  return preloaded != nullptr ? std::optional<std::uint64_t>(preloaded->digest) : std::nullopt;
}

/// `PROGRAM --fork-server --map DIR [--seed S] [--scenario FILE]`: loads the map folder as the gis
/// does, then forks one agent per request, each running `agent_main(argc, argv, &preloaded)`.
/// Nothing before the fork may start a thread: each child keeps only this one.
int serve_agent_forks(int argc, char** argv, const std::string& program,
                      const std::function<int(int, char**, Preloaded*)>& agent_main);

/// The map: a forked agent has its preloaded copy (Session::join checks it against the kernel's
/// digest); others receive it from the gis. `said` gets a line for the log.
World obtain_world(transport::Participant& participant, Preloaded* preloaded, transport::Deadline deadline,
                   const gis::ReceiveHooks& hooks, const std::function<void(const std::string&)>& said);

class Session;

/// What an agent process has once it started: the world (checked against the gis's) and the
/// agent it controls.
struct Joined {
  World world;
  EntityId me = kNoEntity;
};
/// The start of every FAIS agent process: the map (obtain_world, from `preloaded` when forked),
/// then the join as `kind` (Session::join), each step a line "PROGRAM: ..." on stdout. One
/// deadline for both: the launcher's start-up deadline.
Joined start_agent(transport::Participant& participant, Session& session, Preloaded* preloaded, msg::AgentKind kind,
                   const std::string& program, transport::Deadline deadline, const std::function<bool()>& stopped);

class Session {
public:
  /// Readers and writers on `participant`; with `wanted` the sense reader is made at once, so the
  /// kernel's writer has matched it by the first cycle.
  Session(transport::Participant& participant, std::string sender, EntityId wanted);
  ~Session();

  /// Asks the kernel for `wanted` (or any free agent of `kind`) until it answers; a body still
  /// held by a killed predecessor is asked for again once the kernel has seen that process go.
  /// Throws fais::Error when refused or when no reply comes before the deadline.
  /// `world_digest`: the digest of the world this agent holds when it did not check it with the
  /// gis (a forked agent); an accepted reply with another digest throws Error naming both.
  EntityId join(msg::AgentKind kind, const std::string& team, transport::Deadline deadline, const std::function<bool()>& stopped,
                const std::function<void(const std::string&)>& said, std::optional<std::uint64_t> world_digest = std::nullopt);

  /// Waits until `deadline` for senses; returns this agent's own (a foreign one is counted).
  std::vector<msg::AgentSense> senses(transport::Deadline deadline);
  /// Hands each of its senses to `on_sense`, in order, until `stopped` or the kernel has gone.
  /// Throws fais::Error when no sense came for `timeout`.
  void each_sense(const std::function<bool()>& stopped, std::chrono::seconds timeout,
                  const std::function<void(const msg::AgentSense&)>& on_sense);
  /// The kernel that sent this agent's senses has left the domain.
  bool kernel_gone() const { return kernel_->gone; }
  int foreign_senses() const { return foreign_senses_; }
  void send(const msg::AgentCommand& command);
  EntityId me() const { return me_; }

private:
  void read_senses_of(EntityId agent);

  /// Shared with the participant's lost-participant callback, which may run until the
  /// participant itself is gone (after this session).
  struct KernelWatch {
    std::mutex mutex;
    std::string participant;  ///< GUID prefix of the senses' writer
    std::atomic<bool> gone{false};
  };

  transport::Participant& participant_;
  std::string sender_;
  EntityId wanted_;
  EntityId me_ = kNoEntity;
  std::shared_ptr<KernelWatch> kernel_ = std::make_shared<KernelWatch>();
  int foreign_senses_ = 0;
  std::unique_ptr<transport::Reader<msg::AgentSense>> senses_;
  transport::Reader<msg::AgentConnectReply> replies_;
  transport::Writer<msg::AgentConnect> connect_;
  transport::Writer<msg::AgentCommand> commands_;
};

/// What an agent node holds once it started: its participant and session, the world and the
/// agent it joined as, and the road graph of that world.
struct AgentLink {
  std::optional<transport::Participant> participant;
  std::optional<Session> session;
  World world;
  EntityId me = kNoEntity;
  std::optional<RoadGraph> graph;
};

/// A node's start (start_agent with what every node sets up around it): the participant of
/// `flags` (kernel-only when forked: the map is here already), the session asking for `wanted`,
/// the map and the join as `kind` within the launcher's start deadline (60 s without one), the
/// road graph (the preloaded one when forked).
void join_run(AgentLink& link, const transport::NodeFlags& flags, const std::string& program, EntityId wanted, Preloaded* preloaded,
              msg::AgentKind kind, const std::function<bool()>& stopped);

}  // namespace fais::agent
