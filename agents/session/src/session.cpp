#include "fais/agent/session.hpp"

#include <sstream>

#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <optional>
#include <thread>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/process/fork_server.hpp"
#include "fais/transport/topics.hpp"
#include "fais/transport/world_codec.hpp"

namespace fais::agent {

using namespace std::chrono_literals;
using transport::Clock;

namespace {

/// The map folder loaded on a thread of its own, then copied onto this one. glibc gives that
/// thread its own malloc arena, so the loader's temporaries (the GML documents, the digest's
/// parts: kobe 13 MB in ~2 300 free chunks between the world's blocks) are freed there, and the
/// copy fills this thread's untouched arena in one run. Forked children allocated from those
/// holes, and every block they split or cleared was a page shared with this process: a
/// copy-on-write fault each (unlink_chunk was 30-40% of an agent's start-up faults, `perf record
/// -e page-faults`, issue 11). The loading arena, emptied and trimmed, is what the children's
/// threads reuse. No thread is left when forking starts (serve_forks' condition).
Preloaded load_compact(const std::filesystem::path& map_dir, const gis::LoadOptions& load) {
  Preloaded preloaded;
  std::exception_ptr failure;
  std::thread loader([&] {
    try {
      preloaded.world = gis::load_map_folder(map_dir, load);
      preloaded.digest = transport::world_digest(preloaded.world);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  loader.join();
  if (failure) std::rethrow_exception(failure);
  World compact = preloaded.world;  // this thread's arena, one run of blocks
  preloaded.world = std::move(compact);  // frees the loader's copy into the loader's arena
  preloaded.graph.emplace(preloaded.world.map);
  // Every child maps what this process has resident: hand the freed memory back first, or each
  // agent's RSS carries it (paris: 38 MB per agent without this, against 20 MB exec'd).
  ::malloc_trim(0);
  return preloaded;
}

}  // namespace

int serve_agent_forks(int argc, char** argv, const std::string& program, const std::function<int(int, char**, Preloaded*)>& agent_main) {
  CLI::App app{program + " --fork-server: forks agents that share one loaded map", program};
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
    gis::LoadOptions load;
    load.scenario = scenario;
    load.seed = seed;
    preloaded = load_compact(map_dir, load);
  } catch (const std::exception& e) {
    std::cerr << program << " --fork-server: " << e.what() << std::endl;
    return 2;
  }
  std::cerr << program << " --fork-server: " << preloaded.world.map.name << " loaded, digest " << std::hex << preloaded.digest << std::dec
            << "; forking agents" << std::endl;
  return launch::serve_forks(
      STDIN_FILENO, STDOUT_FILENO,
      [&](std::vector<std::string>& args) {
        std::vector<char*> child_argv;
        for (std::string& a : args) child_argv.push_back(a.data());
        child_argv.push_back(nullptr);
        return agent_main(static_cast<int>(args.size()), child_argv.data(), &preloaded);
      },
      launch::ServerArgs{argc, argv});
}

World obtain_world(transport::Participant& participant, Preloaded* preloaded, transport::Deadline deadline,
                   const gis::ReceiveHooks& hooks, const std::function<void(const std::string&)>& said) {
  if (preloaded != nullptr) {
    said("map preloaded (the kernel's connect reply checks it)");
    return std::move(preloaded->world);
  }
  World world = gis::receive_world(participant, deadline, hooks);
  said("map received");
  return world;
}

Session::Session(transport::Participant& participant, std::string sender, EntityId wanted)
    : participant_(participant), sender_(std::move(sender)), wanted_(wanted), replies_(participant), connect_(participant),
      commands_(participant) {
  if (wanted >= 0) read_senses_of(wanted);
  // No kernel/cycle reader: its two samples per cycle to every agent were half of a full team's
  // datagrams (paris, 90 agents: ~360 of ~740 per cycle). An agent ends when the kernel that
  // sent its senses leaves the domain (a clean exit says so at once; a crash within the lease).
  participant.on_participant_lost([watch = kernel_](const std::string& who) {
    std::lock_guard lock(watch->mutex);
    if (!watch->participant.empty() && who == watch->participant) watch->gone = true;
  });
}

Session::~Session() = default;

void Session::read_senses_of(EntityId agent) {
  // Its own sense only (kernel/sense is partitioned by agent).
  senses_ = std::make_unique<transport::Reader<msg::AgentSense>>(participant_, std::function<void()>{},
                                                                 transport::Partition{transport::agent_partition(agent)});
}

EntityId Session::join(msg::AgentKind kind, const std::string& team, transport::Deadline deadline, const std::function<bool()>& stopped,
                       const std::function<void(const std::string&)>& said, std::optional<std::uint64_t> world_digest) {
  std::uint32_t attempt = 0;
  msg::AgentConnect ask;
  ask.header().sender(sender_);
  ask.kind(kind);
  ask.team(team);
  auto send_ask = [&] {
    ask.request_id((static_cast<std::uint64_t>(::getpid()) << 32) | ++attempt);
    connect_.write(ask);
  };
  ask.wanted(wanted_);
  // Ask until the kernel answers (its reader may match after our first write). A restarted
  // agent may find its body still held by its killed predecessor until the kernel sees that
  // participant's lease expire (4 s): then it asks again.
  connect_.wait_for_readers(1, deadline);
  said("kernel matched");
  send_ask();
  const auto connect_deadline = std::max(deadline, Clock::now() + 5s);
  auto ask_again = Clock::time_point::max();
  while (me_ == kNoEntity) {
    if (stopped() || Clock::now() >= connect_deadline) throw Error("no reply from the kernel to AgentConnect");
    replies_.wait(Clock::now() + 200ms);
    for (const auto& r : replies_.take()) {
      if (r.request_id() != ask.request_id()) continue;
      if (r.accepted()) {
        if (world_digest && r.world_digest() != *world_digest) {
          std::ostringstream why;
          why << "the kernel runs another world (digest " << std::hex << r.world_digest() << ") than this agent was forked with (" << *world_digest
              << "): the map folder changed while the run started; start it again";
          throw Error(why.str());
        }
        me_ = r.agent().id();
      } else if (r.reason().find("controlled by another process") != std::string::npos) {
        // Soon: a lockstep kernel runs on without this agent at ~100 cycles/s once it has seen
        // the old process go.
        said(r.reason() + "; asking again in 100 ms");
        ask_again = Clock::now() + 100ms;
      } else {
        throw Error("the kernel refused: " + r.reason());
      }
    }
    if (me_ == kNoEntity && Clock::now() >= ask_again) {
      ask_again = Clock::time_point::max();
      send_ask();
    }
  }
  if (me_ != wanted_) read_senses_of(me_);
  return me_;
}

Joined start_agent(transport::Participant& participant, Session& session, Preloaded* preloaded, msg::AgentKind kind,
                   const std::string& program, transport::Deadline deadline, const std::function<bool()>& stopped) {
  auto say = [&program](const std::string& what) { std::cout << program << ": " << what << std::endl; };
  gis::ReceiveHooks hooks;
  hooks.keep_going = [&stopped] { return !stopped(); };
  Joined joined;
  const auto digest = digest_to_check(preloaded);  // before the world moves out of it
  joined.world = obtain_world(participant, preloaded, deadline, hooks, say);
  joined.me = session.join(kind, "fais", deadline, stopped, say, digest);
  return joined;
}

void join_run(AgentLink& link, const transport::NodeFlags& flags, const std::string& program, EntityId wanted, Preloaded* preloaded,
              msg::AgentKind kind, const std::function<bool()>& stopped) {
  transport::ParticipantOptions options = flags.participant(program);
  options.kernel_only = preloaded != nullptr;
  link.participant.emplace(options);
  link.session.emplace(*link.participant, program, wanted);
  Joined joined = start_agent(*link.participant, *link.session, preloaded, kind, program, flags.start_deadline(60s), stopped);
  link.world = std::move(joined.world);
  link.me = joined.me;
  link.graph.emplace(take_road_graph(preloaded, link.world));
}

void Session::each_sense(const std::function<bool()>& stopped, std::chrono::seconds timeout,
                         const std::function<void(const msg::AgentSense&)>& on_sense) {
  auto last_sense = Clock::now();
  while (!stopped() && !kernel_gone()) {
    for (const auto& sense : senses(Clock::now() + 200ms)) {
      last_sense = Clock::now();
      on_sense(sense);
    }
    if (Clock::now() - last_sense > timeout) throw Error("no sense for " + std::to_string(timeout.count()) + " s");
  }
}

std::vector<msg::AgentSense> Session::senses(transport::Deadline deadline) {
  std::vector<msg::AgentSense> out;
  senses_->wait(deadline);
  for (auto& [sense, origin] : senses_->take_with_origin()) {
    {
      std::lock_guard lock(kernel_->mutex);
      kernel_->participant = origin.participant;
    }
    if (sense.agent() != me_) {
      // The partition keeps other agents' senses off this reader; one here is a fault.
      ++foreign_senses_;
      continue;
    }
    out.push_back(std::move(sense));
  }
  return out;
}

void Session::send(const msg::AgentCommand& command) { commands_.write(command); }

}  // namespace fais::agent
