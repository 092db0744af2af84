// The kernel as a process when the run does not go smoothly: brigades jam at a narrow road and
// must queue, and an agent process is killed mid-run and restarted. gis, kernel and
// scripted_agent processes on sakae over real DDS; the checks read the run record.

#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "fais/core/error.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/kernel/traffic.hpp"
#include "kernel_run.hpp"

namespace {

using namespace std::chrono_literals;
using fais::EntityId;
using fais::kernel::RunRecord;
using fais_test::AgentSpec;
using fais_test::Clock;
using fais_test::describe_faults;
using fais_test::KernelRun;
using fais_test::Record;

constexpr int kIgnoreUntil = 3;  // sakae's kernel.agents.ignoreuntil: nobody moves in cycles 1-2
constexpr int kJammed = 4;       // brigades sent through the narrow road

// ---- the traffic test -------------------------------------------------------------------------

/// A narrow road and a walk through it: kJammed brigades start together in building `start` and
/// walk to building `goal`; the BFS path `route` between them passes `road`.
struct Jam {
  EntityId start = fais::kNoEntity, road = fais::kNoEntity, goal = fais::kNoEntity;
  std::vector<EntityId> route;
  int cycles = 0;  ///< cycles the in-process replay needed until every brigade arrived
};

/// What the kernel's traffic model does to kJammed agents in `start` that walk, from cycle
/// kIgnoreUntil on, the BFS path from where they are to `goal` (scripted_agent --goal).
struct Replay {
  int cycles = 0;          ///< until every agent is in `goal`; 0 if they never all arrive
  bool queued = false;     ///< after some cycle one agent held `road` and all others waited for it
  bool all_passed = true;  ///< every agent walked through `road`
};

Replay replay_traffic(const fais::Map& map, const fais::RoadGraph& graph, const fais::kernel::TrafficConfig& config, const Jam& jam) {
  using namespace fais::kernel;
  Traffic traffic(map, config);
  std::vector<AgentPlacement> agents;
  for (EntityId id = 1; id <= kJammed; ++id) agents.push_back({id, jam.start, map.area(jam.start)->centroid, true});
  std::vector<bool> passed(kJammed, false);
  Replay r;
  for (int cycle = 1; cycle <= 40 && r.cycles == 0; ++cycle) {
    std::vector<MoveRequest> moves;
    for (const AgentPlacement& a : agents) {
      if (cycle < kIgnoreUntil || a.area == jam.goal) continue;
      if (auto p = graph.bfs_path(a.area, jam.goal)) moves.push_back({a.agent, p->areas, std::nullopt});
    }
    int waiting = 0;
    for (const MoveResult& m : traffic.step(cycle, moves, agents).results) {
      if (m.cause == StopCause::kFull && m.blocking_road == jam.road) ++waiting;
      if (std::find(m.areas.begin(), m.areas.end(), jam.road) != m.areas.end()) passed[static_cast<std::size_t>(m.agent - 1)] = true;
    }
    const auto on_road = std::count_if(agents.begin(), agents.end(), [&](const AgentPlacement& a) { return a.area == jam.road; });
    if (on_road == 1 && waiting == kJammed - 1) r.queued = true;
    if (std::all_of(agents.begin(), agents.end(), [&](const AgentPlacement& a) { return a.area == jam.goal; })) r.cycles = cycle;
  }
  r.all_passed = std::all_of(passed.begin(), passed.end(), [](bool b) { return b; });
  return r;
}

/// The first (by road id, then building ids) road of capacity 1 per direction with exactly two
/// neighbours, and buildings 2-3 hops before and after it, for which the traffic model makes
/// brigades that start together queue: one holds the road while the others wait in front of
/// it. Then all of them pass it and arrive.
Jam find_jam(const fais::Map& map, const fais::RoadGraph& graph, const fais::kernel::TrafficConfig& config) {
  const fais::kernel::Traffic traffic(map, config);
  for (const fais::Road& road : map.roads) {
    if (traffic.room(road.id)->capacity_per_direction != 1) continue;
    std::set<EntityId> neighbours;
    for (const fais::AreaEdge& e : road.edges) {
      if (e.passable()) neighbours.insert(e.neighbour);
    }
    if (neighbours.size() != 2) continue;
    const std::vector<int> hops = graph.bfs_hops(road.id);
    std::vector<EntityId> near;
    for (const fais::Building& b : map.buildings) {
      const int h = hops[*graph.node_of(b.id)];
      if (h >= 2 && h <= 3) near.push_back(b.id);
    }
    for (EntityId start : near) {
      for (EntityId goal : near) {
        const auto path = graph.bfs_path(start, goal);
        if (!path || std::find(path->areas.begin(), path->areas.end(), road.id) == path->areas.end()) continue;
        Jam jam{start, road.id, goal, path->areas};
        const Replay r = replay_traffic(map, graph, config, jam);
        if (r.cycles > 0 && r.queued && r.all_passed) {
          jam.cycles = r.cycles;
          return jam;
        }
      }
    }
  }
  throw std::runtime_error("sakae has no narrow road where brigades queue");
}

TEST_CASE("agents sent into one narrow road queue rather than pass through each other", "[e2e][kernel][traffic]") {
  const fais::World sakae = fais::gis::load_map_folder(fais_test::sakae());
  const fais::RoadGraph graph(sakae.map);
  const auto config = fais::kernel::TrafficConfig::from(fais::gis::load_map_config(fais_test::sakae()));
  const Jam jam = find_jam(sakae.map, graph, config);
  const fais::kernel::Traffic traffic(sakae.map, config);
  const int capacity = traffic.room(jam.road)->capacity_per_direction;
  std::string route;
  for (EntityId id : jam.route) route += " " + std::to_string(id);
  INFO("start " << jam.start << ", narrow road " << jam.road << " (capacity " << capacity << " per direction), goal " << jam.goal
                << ", route" << route);

  KernelRun run("traffic", std::vector<EntityId>(kJammed, jam.start));
  std::vector<AgentSpec> agents = run.one_agent_each();
  for (AgentSpec& a : agents) {
    a.talk = false;
    if (!a.station) a.goal = jam.goal;
  }
  const int cycles = jam.cycles + 5;
  run.start({cycles, 2000}, agents);
  const auto exit = run.finish(Clock::now() + 120s);
  INFO(run.logs());
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  const Record r = Record::read(run.record());
  REQUIRE(r.run.at("status") == "complete");
  REQUIRE(static_cast<int>(r.cycles.size()) == cycles);

  // The record has where each brigade is after each cycle. With 40 m a cycle and roads under
  // 10 m, the queue waits one cycle in front of the road and then drains within the next, so the
  // order inside that cycle is the traffic model's (ascending id, retried); what the record shows
  // is the road never over capacity, the others stopped in front while one holds it, and no
  // brigade ever behind one it was ahead of.
  const auto index_on_route = [&](EntityId area) {
    const auto it = std::find(jam.route.begin(), jam.route.end(), area);
    return it == jam.route.end() ? -1 : static_cast<int>(it - jam.route.begin());
  };
  const int road_at = index_on_route(jam.road);
  const std::vector<EntityId> brigades = run.brigades();
  std::map<EntityId, std::vector<int>> progress;  // by brigade, per cycle 0..cycles
  std::vector<std::string> faults;
  int stopped = 0, queued = 0;
  for (EntityId b : brigades) progress[b].push_back(0);
  for (int c = 1; c <= cycles; ++c) {
    std::map<EntityId, int> on_road;
    std::vector<EntityId> holding, waiting;  // on the narrow road; stopped in front of it
    for (EntityId b : brigades) {
      const auto* s = r.state(c, b);
      REQUIRE(s != nullptr);
      const int at = index_on_route(s->area);
      if (at < 0) faults.push_back("cycle " + std::to_string(c) + ": brigade " + std::to_string(b) + " left the route, in " + std::to_string(s->area));
      progress[b].push_back(at);
      if (sakae.map.road(s->area) != nullptr) ++on_road[s->area];
      if (s->area == jam.road) holding.push_back(b);
      if (s->status == "stopped") {
        ++stopped;
        if (at >= road_at) faults.push_back("cycle " + std::to_string(c) + ": brigade " + std::to_string(b) + " stopped past the narrow road");
        if (at >= 0 && at < road_at) waiting.push_back(b);
      }
    }
    // The queue: one brigade holds the road, every other one waits in front of it; the lower id
    // goes first.
    if (holding.size() == 1 && static_cast<int>(waiting.size()) == kJammed - 1) {
      ++queued;
      if (holding[0] != brigades[0]) faults.push_back("cycle " + std::to_string(c) + ": brigade " + std::to_string(holding[0]) + " went first");
    }
    // Everyone walks the same way, so a road's count is its count in that direction.
    for (const auto& [road, n] : on_road) {
      if (n > traffic.room(road)->capacity_per_direction) {
        faults.push_back("cycle " + std::to_string(c) + ": " + std::to_string(n) + " brigades on road " + std::to_string(road));
      }
    }
  }
  INFO(describe_faults(faults));
  REQUIRE(faults.empty());
  REQUIRE(queued > 0);
  REQUIRE(stopped >= kJammed - 1);

  // No overtaking: once a brigade is ahead of another along the route, it is never behind it.
  // The queue lets the lower id go first, so they pass the narrow road in id order.
  std::vector<int> passed, arrived;
  for (EntityId b : brigades) {
    const auto& p = progress[b];
    const auto first = [&](auto pred) { return static_cast<int>(std::find_if(p.begin(), p.end(), pred) - p.begin()); };
    passed.push_back(first([&](int at) { return at > road_at; }));
    arrived.push_back(first([&](int at) { return at == static_cast<int>(jam.route.size()) - 1; }));
    INFO("brigade " << b);
    REQUIRE(arrived.back() <= cycles);
    for (EntityId other : brigades) {
      const auto& q = progress[other];
      for (std::size_t t = 0; t + 1 < p.size(); ++t) {
        if (p[t] > q[t]) {
          for (std::size_t u = t + 1; u < p.size(); ++u) {
            INFO("brigade " << other << ", cycles " << t << " and " << u);
            REQUIRE(p[u] >= q[u]);
          }
        }
      }
    }
  }
  REQUIRE(std::is_sorted(passed.begin(), passed.end()));
  REQUIRE(std::is_sorted(arrived.begin(), arrived.end()));
}

// ---- the fault test ---------------------------------------------------------------------------

/// Polls the record until `done` holds for it, with a short wait on the kernel between polls
/// (a wait on a condition: it returns early if the kernel ends). Fails at the deadline or if the
/// kernel ends first. A record too young to read (the file exists before its tables do) is not
/// there yet.
template <class Pred>
void wait_for_record(KernelRun& run, Clock::time_point deadline, const char* what, Pred done) {
  std::string last_error;
  for (;;) {
    try {
      if (std::filesystem::exists(run.record()) && done()) return;
    } catch (const fais::Error& e) {
      last_error = e.what();
    }
    INFO("waiting for " << what << "; last read error: " << last_error << "\n" << run.logs());
    REQUIRE(Clock::now() < deadline);
    REQUIRE_FALSE(run.kernel().wait_until(Clock::now() + 50ms).has_value());
  }
}

TEST_CASE("a killed agent is reported missing, the run finishes, and a restarted agent takes its entity back", "[e2e][kernel][fault]") {
  // Real-time mode paces the cycles (500 ms each), so that there are cycles left when the
  // restarted process has read the map and joined; in lockstep the survivor alone would finish
  // the run within a second of the leave.
  constexpr int kCycles = 60;
  KernelRun run("kill", fais_test::sakae_brigade_locations(2));
  const std::vector<AgentSpec> agents = run.one_agent_each();
  const EntityId victim = agents[1].want, survivor = agents[0].want;
  run.start({kCycles, 500, "realtime"}, agents);
  const auto deadline = Clock::now() + 150s;

  int killed_after = 0;
  wait_for_record(run, deadline, "cycle 10", [&] {
    const auto rows = RunRecord::read_cycles(run.record());
    killed_after = rows.empty() ? 0 : rows.back().cycle;
    return killed_after >= 10;
  });
  run.agent(agents[1].name).signal(SIGKILL);
  const auto killed = run.agent(agents[1].name).wait_until(Clock::now() + 10s);
  INFO("killed after cycle " << killed_after << "\n" << run.logs());
  REQUIRE(killed.has_value());
  REQUIRE(killed->signal == SIGKILL);

  const auto event_of = [&](const std::string& kind) -> std::optional<int> {
    for (const auto& e : RunRecord::read_events(run.record())) {
      if (e.row.kind == kind && e.row.subject == victim) return e.cycle;
    }
    return std::nullopt;
  };
  std::optional<int> left;
  wait_for_record(run, deadline, "the leave event", [&] { return (left = event_of("leave")).has_value(); });
  INFO("killed after cycle " << killed_after << ", left in cycle " << *left);
  REQUIRE(*left < kCycles - 10);  // room for the restarted agent
  // The restarted process talks UDP only. With the default profile (shared memory first) it
  // often heard nothing at all, not even the gis (4 of 10 runs; 0 of 9 over UDP): Fast DDS 2.9's
  // SHM transport after a process is killed (see eProsima/Fast-DDS#2811, #5053). A transport
  // problem, not the kernel's; the kernel's side of the restart is what this test checks.
  AgentSpec again = agents[1];
  again.name = "restarted";
  again.qos = fais_test::udp_only_profile(run.dir() / "udp_only.xml");
  run.start_agent(again);

  const auto exit = run.finish(deadline);
  INFO(run.logs());
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  REQUIRE(run.summary()["status"] == "complete");
  REQUIRE(run.agent_exit("restarted").has_value());
  REQUIRE(run.agent_exit("restarted")->ok());
  const Record r = Record::read(run.record());
  REQUIRE(r.run.at("status") == "complete");
  REQUIRE(r.cycles.size() == kCycles);  // the kill did not stall the run
  REQUIRE(r.cycles.back().cycle == kCycles);

  // The record says what happened: idle while the dead process still counted, then its entity
  // left, was uncontrolled, and came back to the restarted process.
  const std::optional<int> rejoined = event_of("rejoin");
  REQUIRE(rejoined.has_value());
  INFO("rejoined in cycle " << *rejoined);
  REQUIRE(*left > killed_after);
  REQUIRE(*rejoined >= *left);
  REQUIRE(*rejoined < kCycles);
  bool idle_seen = false;
  for (const auto& row : r.cycles) {
    if (row.cycle > killed_after && row.cycle < *left && row.agents_idle >= 1) idle_seen = true;
  }
  REQUIRE(idle_seen);
  for (int c = *left; c <= kCycles; ++c) {
    const auto* s = r.state(c, victim);
    REQUIRE(s != nullptr);
    INFO("cycle " << c << ": " << s->status);
    REQUIRE((s->status == "uncontrolled") == (c < *rejoined));
  }

  // The survivor saw every cycle; the restarted process every cycle from its first sense on, which
  // is for the cycle after it joined (or the one after that: a sense written before its reader
  // matched the kernel's volatile writer is lost, as at any start).
  const auto survivor_report = run.report(agents[0].name);
  REQUIRE(survivor_report["agent"] == survivor);
  REQUIRE(survivor_report["senses"].size() == kCycles);
  const auto restarted = run.report("restarted");
  REQUIRE(restarted["agent"] == victim);
  const auto& senses = restarted["senses"];
  REQUIRE_FALSE(senses.empty());
  const int first_sense = senses[0]["cycle"];
  REQUIRE(first_sense > *rejoined);
  REQUIRE(first_sense <= *rejoined + 2);
  REQUIRE(senses.size() == static_cast<std::size_t>(kCycles - first_sense + 1));
  for (std::size_t i = 0; i < senses.size(); ++i) REQUIRE(senses[i]["cycle"] == first_sense + static_cast<int>(i));
  // And its commands count again.
  REQUIRE(std::any_of(r.commands.begin(), r.commands.end(),
                      [&](const auto& c) { return c.row.agent == victim && c.cycle > *rejoined && c.row.accepted; }));
}

}  // namespace
