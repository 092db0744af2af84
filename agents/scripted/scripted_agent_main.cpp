// scripted_agent: a test agent process for the kernel's multi-process tests. It controls one
// agent (a fire brigade unless told otherwise), and each cycle walks a random legal path of 1-4
// adjacent areas (or towards --goal), says a voice message and tells a radio message. --forge
// makes it also send, once each, the bad commands the kernel must reject. At the end it writes a
// JSON report: senses received per cycle, positions, and how many messages each sense carried.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <random>
#include <string_view>

#include "fais/core/geometry.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/agent/session.hpp"
#include "fais/agent/think_times.hpp"
#include "fais/transport/node_flags.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace msg = fais::msg;

msg::Point point(int x, int y) {
  msg::Point p;
  p.x(x);
  p.y(y);
  return p;
}

msg::Utterance utterance(int channel, std::size_t bytes, std::uint8_t fill) {
  msg::Utterance u;
  u.channel(static_cast<std::int16_t>(channel));
  u.payload(std::vector<std::uint8_t>(bytes, fill));
  return u;
}

int agent_main(int argc, char** argv, fais::agent::Preloaded* preloaded);

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--fork-server") return fais::agent::serve_agent_forks(argc, argv, "scripted_agent", agent_main);
  return agent_main(argc, argv, nullptr);
}

namespace {

int agent_main(int argc, char** argv, fais::agent::Preloaded* preloaded) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"scripted_agent: a test agent that walks random legal paths and talks", "scripted_agent"};
  fais::transport::NodeFlags flags;
  int wanted = -1;
  std::uint64_t seed = 1;
  std::string kind = "brigade";
  std::filesystem::path report_file;
  int goal = -1;
  bool talk = true;
  bool forge = false;
  int timeout_s = 120;
  int spray_l = 0;
  int spray_range_mm = 50000;
  app.add_option("--want", wanted, "agent id to ask for (default: any free one)");
  app.add_option("--kind", kind, "brigade or station")->check(CLI::IsMember({"brigade", "station"}));
  app.add_option("--seed", seed, "seed of the random walk");
  app.add_option("--report", report_file, "JSON report written at the end");
  app.add_option("--goal", goal, "walk the BFS path to this area instead of randomly");
  app.add_option("--talk", talk, "say and tell a message every cycle (default true)");
  app.add_flag("--forge", forge, "also send each kind of bad command once");
  app.add_option("--timeout", timeout_s, "seconds without a sense before giving up");
  app.add_option("--spray", spray_l, "litres per cycle to spray on the nearest burning building in range (0: never)");
  app.add_option("--spray-range", spray_range_mm, "how near a burning building must be, mm (fire.extinguish.max-distance)");
  fais::transport::add_node_flags(app, flags);
  const auto started = Clock::now();
  // Wall time since start and CPU time so far: where a full team's start-up goes (issue 11).
  auto since_start = [&] {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    const auto cpu_ms = (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1000 + (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1000;
    return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started).count()) + " ms (cpu " +
           std::to_string(cpu_ms) + " ms, " + std::to_string(usage.ru_minflt) + " page faults)";
  };
  return fais::transport::guarded_main(app, argc, argv, [&] {
    fais::transport::ParticipantOptions participant_options = flags.participant("scripted_agent");
    participant_options.kernel_only = preloaded != nullptr;  // forked: the map is here already
    fais::transport::Participant participant(participant_options);
    std::cout << "scripted_agent: participant up at " << since_start() << std::endl;
    fais::agent::Session session(participant, "scripted_agent", wanted);

    fais::gis::ReceiveHooks hooks;
    hooks.keep_going = [&] { return !stop.stopped(); };
    // One deadline for the whole start (--start-by from the launcher): the map, the kernel, the join.
    const auto start_deadline = flags.start_deadline(60s);
    auto say = [&](const std::string& what) { std::cout << "scripted_agent: " << what << " at " << since_start() << std::endl; };
    const auto digest = fais::agent::digest_to_check(preloaded);  // before the world moves out of it
    const fais::World world = fais::agent::obtain_world(participant, preloaded, start_deadline, hooks, say);
    const fais::RoadGraph graph = fais::agent::take_road_graph(preloaded, world);
    std::mt19937_64 rng(seed);
    const fais::EntityId me = session.join(kind == "station" ? msg::AGENT_KIND_FIRE_STATION : msg::AGENT_KIND_FIRE_BRIGADE, "tests",
                                           start_deadline, [&] { return stop.stopped(); }, say, digest);
    std::cout << "scripted_agent: controls agent " << me << " at " << since_start() << std::endl;

    nlohmann::json report;
    report["agent"] = me;
    report["senses"] = nlohmann::json::array();
    std::size_t heard = 0;  // messages heard in all senses
    report["sprayed"] = nlohmann::json::array();
    std::map<fais::EntityId, int> fieryness;  // what this agent has seen of each building
    bool shutdown = false;  // the kernel is gone
    int forged = 0;
    auto last_sense = Clock::now();
    while (!shutdown && !stop.stopped()) {
      auto senses = session.senses(Clock::now() + 200ms);
      if (session.kernel_gone()) shutdown = true;
      for (auto& sense : senses) {
        last_sense = Clock::now();
        const int cycle = static_cast<int>(sense.header().cycle());
        if (report["senses"].empty()) std::cout << "scripted_agent: first sense (cycle " << cycle << ") at " << since_start() << std::endl;
        report["senses"].push_back({{"cycle", cycle}, {"area", sense.self().position()},
                                    {"x", sense.self().location().x()}, {"y", sense.self().location().y()},
                                    {"hp", sense.self().hp()}, {"buildings", sense.buildings().size()},
                                    {"agents", sense.agents().size()}, {"blockades", sense.blockades().size()}});
        report["senses"].back()["water"] = sense.self().water_l();
        for (const auto& b : sense.buildings()) fieryness[b.id()] = b.fieryness();
        // A count per sense, not an entry per message: the kernel's record has every message and
        // its receivers, and a list here made a kobe team's run folder 49 MB (730 kB per agent).
        report["senses"].back()["heard"] = sense.heard().size();
        heard += sense.heard().size();

        msg::AgentCommand command;
        command.header().cycle(static_cast<std::uint32_t>(cycle));
        command.header().sender("scripted_agent");
        command.agent(me);
        command.destination(point(-1, -1));
        command.target(-1);
        const fais::EntityId here = sense.self().position();
        std::vector<fais::EntityId> path;
        if (goal >= 0 && goal != here) {
          if (auto p = graph.bfs_path(here, goal)) path = p->areas;
        } else if (goal < 0) {
          // A random walk of 1-4 hops: each next area shares a passable edge with the last.
          const int hops = std::uniform_int_distribution<int>(1, 4)(rng);
          path.push_back(here);
          for (int i = 0; i < hops; ++i) {
            const auto node = graph.node_of(path.back());
            const auto [first, last] = graph.arcs_of(*node);
            if (first == last) break;
            const auto pick = std::uniform_int_distribution<std::uint32_t>(first, last - 1)(rng);
            path.push_back(graph.id_of(graph.arc(pick).to));
          }
        }
        // --spray: the nearest building seen burning (fieryness 1-3); spray it when in range, else
        // walk towards it.
        fais::EntityId fire = fais::kNoEntity;
        double fire_distance = 0;
        if (spray_l > 0 && kind == "brigade") {
          for (const auto& [id, f] : fieryness) {
            const fais::Building* b = world.map.building(id);
            if (b == nullptr || f < 1 || f > 3) continue;
            const double d = fais::distance_mm(fais::Point{sense.self().location().x(), sense.self().location().y()}, b->centroid);
            if (fire == fais::kNoEntity || d < fire_distance) {
              fire = id;
              fire_distance = d;
            }
          }
        }
        if (fire != fais::kNoEntity && fire_distance <= spray_range_mm && sense.self().water_l() > 0) {
          command.action(msg::ACTION_KIND_EXTINGUISH);
          command.target(fire);
          command.water_l(std::min(spray_l, sense.self().water_l()));
          report["sprayed"].push_back({{"cycle", cycle}, {"target", fire}, {"water", command.water_l()}});
        } else if (fire != fais::kNoEntity) {
          if (auto p = graph.bfs_path(here, fire)) {
            path = p->areas;
            if (path.size() > 1) path.pop_back();  // up to its door; spraying works from outside
          }
          command.action(path.size() > 1 ? msg::ACTION_KIND_MOVE : msg::ACTION_KIND_REST);
          if (path.size() > 1) command.path(path);
        } else if (kind == "brigade" && path.size() > 1) {
          command.action(msg::ACTION_KIND_MOVE);
          command.path(path);
        } else {
          command.action(msg::ACTION_KIND_REST);
        }
        if (talk) {
          command.say().push_back(utterance(0, 16, static_cast<std::uint8_t>(me)));
          command.say().push_back(utterance(1, 32, static_cast<std::uint8_t>(cycle)));
          // Radio needs a subscription; commands are ignored before kernel.agents.ignoreuntil (3),
          // so ask in each of the first cycles.
          if (cycle <= fais::agent::kSubscribeUntilCycle) {
            command.change_subscription(true);
            command.subscribe({1});
          }
        }
        // One forgery per cycle from cycle 4 (after kernel.agents.ignoreuntil): the last three
        // ride in this cycle's own command, the others come as an extra command.
        const int forgery = forge && cycle >= 4 && forged < 7 ? forged++ : -1;
        if (forgery == 4 && kind == "brigade") {  // a path through areas that do not touch
          const fais::EntityId far = world.map.roads.back().id == here ? world.map.roads.front().id : world.map.roads.back().id;
          command.action(msg::ACTION_KIND_MOVE);
          command.path({here, far});
        }
        if (forgery == 5) {  // over the channel's size: in place of its own voice message (messages.max 1)
          std::erase_if(command.say(), [](const msg::Utterance& u) { return u.channel() == 0; });
          command.say().push_back(utterance(0, 100000, 1));
        }
        if (forgery == 6) {                                                   // over the subscription limit
          command.change_subscription(true);
          command.subscribe({0, 1, 2, 3, 4, 5});
        }
        // Written before the agent's own command: one writer's samples arrive in order, so the kernel
        // has the forgery before the agent's answer can end the cycle (lockstep).
        if (forgery >= 0 && forgery <= 3) {
          msg::AgentCommand bad = command;
          bad.say().clear();
          bad.change_subscription(false);
          if (forgery == 0) bad.agent(987654);  // unknown agent
          if (forgery == 1) {                   // another agent's id
            const auto& agents = world.scenario.agents;
            bad.agent(me == agents.back().id ? agents.front().id : agents.back().id);
          }
          if (forgery == 2) bad.header().cycle(static_cast<std::uint32_t>(cycle + 5));  // wrong cycle
          // forgery 3: the same command again, a second action in one cycle
          session.send(bad);
        }
        session.send(command);
      }
      if (Clock::now() - last_sense > std::chrono::seconds(timeout_s)) throw fais::Error("no sense for " + std::to_string(timeout_s) + " s");
    }
    report["foreign_senses"] = session.foreign_senses();
    report["heard"] = heard;
    if (!report_file.empty()) std::ofstream(report_file) << report.dump() << "\n";
    std::cout << "scripted_agent: " << report["senses"].size() << " senses, " << heard << " messages heard, done at " << since_start() << "\n";
    if (const std::string drops = flags.report_drops(participant); !drops.empty()) std::cout << "scripted_agent: " << drops << "\n";
    return 0;
  });
}

}  // namespace
