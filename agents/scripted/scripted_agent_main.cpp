// scripted_agent: a test agent process for the kernel's multi-process tests. It controls one
// agent (a fire brigade unless told otherwise), and each cycle walks a random legal path of 1-4
// adjacent areas (or towards --goal), says a voice message and tells a radio message. --forge
// makes it also send, once each, the bad commands the kernel must reject. At the end it writes a
// JSON report: senses received per cycle, positions, and how many messages each sense carried.
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <atomic>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <string_view>

#include "fais/core/geometry.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/launch/fork_server.hpp"
#include "fais/transport/world_codec.hpp"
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

/// What a fork server loaded for every agent it forks (fork_server.hpp).
struct Preloaded {
  fais::World world;
  std::uint64_t digest = 0;
};

int agent_main(int argc, char** argv, Preloaded* preloaded);

/// `scripted_agent --fork-server --map DIR [--seed S] [--scenario FILE]`: loads the map folder as
/// the gis does, then forks one agent per request (argv as for a scripted_agent of its own).
/// Nothing here may start a thread: each child keeps only this one.
int serve_forks(int argc, char** argv) {
  CLI::App app{"scripted_agent --fork-server: forks scripted agents that share one loaded map", "scripted_agent"};
  std::filesystem::path map_dir;
  std::optional<std::filesystem::path> scenario;
  std::optional<std::uint64_t> seed;
  bool serve = false;
  app.add_flag("--fork-server", serve, "serve forks on stdin/stdout")->required();
  app.add_option("--map", map_dir, "map folder, as given to the gis")->required();
  app.add_option("--scenario", scenario, "scenario file, as given to the gis");
  app.add_option("--seed", seed, "random seed, as given to the gis");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  Preloaded preloaded;
  try {
    fais::gis::LoadOptions load;
    load.scenario = scenario;
    load.seed = seed;
    preloaded.world = fais::gis::load_map_folder(map_dir, load);
    preloaded.digest = fais::transport::world_digest(preloaded.world);
    // Every child maps what this process has resident: hand the loader's freed memory (the GML
    // documents, the digest's parts) back first, or each agent's RSS carries it (paris: 38 MB
    // per agent without this, against 20 MB exec'd).
    ::malloc_trim(0);
  } catch (const std::exception& e) {
    std::cerr << "scripted_agent --fork-server: " << e.what() << std::endl;
    return 2;
  }
  std::cerr << "scripted_agent --fork-server: " << preloaded.world.map.name << " loaded, digest " << std::hex << preloaded.digest
            << std::dec << "; forking agents" << std::endl;
  return fais::launch::serve_forks(STDIN_FILENO, STDOUT_FILENO, [&](std::vector<std::string>& args) {
    std::vector<char*> child_argv;
    for (std::string& a : args) child_argv.push_back(a.data());
    child_argv.push_back(nullptr);
    return agent_main(static_cast<int>(args.size()), child_argv.data(), &preloaded);
  }, fais::launch::ServerArgs{argc, argv});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--fork-server") return serve_forks(argc, argv);
  return agent_main(argc, argv, nullptr);
}

namespace {

int agent_main(int argc, char** argv, Preloaded* preloaded) {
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
           std::to_string(cpu_ms) + " ms)";
  };
  return fais::transport::guarded_main(app, argc, argv, [&] {
    // Before the participant, whose DDS thread reads them until it is gone.
    std::mutex kernel_mutex;
    std::string kernel_participant;  // GUID prefix of the senses' writer
    std::atomic<bool> kernel_gone{false};
    fais::transport::Participant participant(flags.participant("scripted_agent"));
    std::cout << "scripted_agent: participant up at " << since_start() << std::endl;
    // Its own sense only (kernel/sense is partitioned by agent): made before asking when the
    // agent knows which it wants, so the kernel's writer has matched it by the first cycle.
    std::unique_ptr<fais::transport::Reader<msg::AgentSense>> senses;
    auto read_senses_of = [&](fais::EntityId agent) {
      senses = std::make_unique<fais::transport::Reader<msg::AgentSense>>(
          participant, std::function<void()>{}, fais::transport::Partition{fais::transport::agent_partition(agent)});
    };
    if (wanted >= 0) read_senses_of(wanted);
    // No kernel/cycle reader: its two samples per cycle to every agent were half of a full
    // team's datagrams (paris, 90 agents: ~360 of ~740 per cycle). An agent ends when the
    // kernel that sent its senses leaves the domain (a clean exit says so at once; a crash
    // within the 4 s lease).
    participant.on_participant_lost([&](const std::string& who) {
      std::lock_guard lock(kernel_mutex);
      if (!kernel_participant.empty() && who == kernel_participant) kernel_gone = true;
    });
    fais::transport::Reader<msg::AgentConnectReply> replies(participant);
    fais::transport::Writer<msg::AgentConnect> connect(participant);
    fais::transport::Writer<msg::AgentCommand> commands(participant);

    fais::gis::ReceiveHooks hooks;
    hooks.keep_going = [&] { return !stop.stopped(); };
    // One deadline for the whole start (--start-by from the launcher): the map, the kernel, the join.
    const auto start_deadline = flags.start_deadline(60s);
    // Forked with the map loaded: the gis's digest says whether it is the world served (one
    // small sample); otherwise, or when the gis serves another, the whole map over DDS.
    const bool have_map = preloaded != nullptr && fais::gis::gis_serves(participant, preloaded->digest, start_deadline, hooks);
    if (preloaded != nullptr && !have_map) std::cout << "scripted_agent: the gis serves another world than the fork server loaded; receiving it" << std::endl;
    const fais::World world = have_map ? std::move(preloaded->world) : fais::gis::receive_world(participant, start_deadline, hooks);
    std::cout << "scripted_agent: map " << (have_map ? "confirmed" : "received") << " at " << since_start() << std::endl;
    const fais::RoadGraph graph(world.map);
    std::mt19937_64 rng(seed);

    // Handshake: ask until the kernel answers (its reader may match after our first write). A
    // restarted agent may find its body still held by its killed predecessor until the kernel
    // sees that participant's lease expire (4 s): then it asks again.
    std::uint32_t attempt = 0;
    msg::AgentConnect ask;
    ask.header().sender("scripted_agent");
    ask.kind(kind == "station" ? msg::AGENT_KIND_FIRE_STATION : msg::AGENT_KIND_FIRE_BRIGADE);
    ask.wanted(wanted);
    ask.team("tests");
    auto send_ask = [&] {
      ask.request_id((static_cast<std::uint64_t>(::getpid()) << 32) | ++attempt);
      connect.write(ask);
    };
    connect.wait_for_readers(1, start_deadline);
    std::cout << "scripted_agent: kernel matched at " << since_start() << std::endl;
    send_ask();
    fais::EntityId me = fais::kNoEntity;
    const auto connect_deadline = std::max(start_deadline, Clock::now() + 5s);
    auto ask_again = Clock::time_point::max();
    while (me == fais::kNoEntity) {
      if (stop.stopped() || Clock::now() >= connect_deadline) throw fais::Error("no reply from the kernel to AgentConnect");
      replies.wait(Clock::now() + 200ms);
      for (const auto& r : replies.take()) {
        if (r.request_id() != ask.request_id()) continue;
        if (r.accepted()) {
          me = r.agent().id();
        } else if (r.reason().find("controlled by another process") != std::string::npos) {
          // Soon: a lockstep kernel runs on without this agent at ~100 cycles/s once it has
          // seen the old process go.
          std::cout << "scripted_agent: " << r.reason() << "; asking again in 100 ms" << std::endl;
          ask_again = Clock::now() + 100ms;
        } else {
          throw fais::Error("the kernel refused: " + r.reason());
        }
      }
      if (me == fais::kNoEntity && Clock::now() >= ask_again) {
        ask_again = Clock::time_point::max();
        send_ask();
      }
    }
    if (me != wanted) read_senses_of(me);
    std::cout << "scripted_agent: controls agent " << me << " at " << since_start() << std::endl;

    nlohmann::json report;
    report["agent"] = me;
    report["senses"] = nlohmann::json::array();
    std::size_t heard = 0;  // messages heard in all senses
    report["sprayed"] = nlohmann::json::array();
    std::map<fais::EntityId, int> fieryness;  // what this agent has seen of each building
    int foreign_senses = 0;                    // senses of other agents that reached this reader
    bool shutdown = false;  // the kernel is gone
    int forged = 0;
    auto last_sense = Clock::now();
    while (!shutdown && !stop.stopped()) {
      senses->wait(Clock::now() + 200ms);
      if (kernel_gone) shutdown = true;
      for (auto& [sense, origin] : senses->take_with_origin()) {
        {
          std::lock_guard lock(kernel_mutex);
          kernel_participant = origin.participant;
        }
        if (sense.agent() != me) {
          // The partition keeps other agents' senses off this reader; one here is a fault.
          ++foreign_senses;
          continue;
        }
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
          if (cycle <= 5) {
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
          commands.write(bad);
        }
        commands.write(command);
      }
      if (Clock::now() - last_sense > std::chrono::seconds(timeout_s)) throw fais::Error("no sense for " + std::to_string(timeout_s) + " s");
    }
    report["foreign_senses"] = foreign_senses;
    if (!report_file.empty()) std::ofstream(report_file) << report.dump() << "\n";
    report["heard"] = heard;
    std::cout << "scripted_agent: " << report["senses"].size() << " senses, " << heard << " messages heard, done at " << since_start() << "\n";
    if (const std::string drops = flags.report_drops(participant); !drops.empty()) std::cout << "scripted_agent: " << drops << "\n";
    return 0;
  });
}

}  // namespace
