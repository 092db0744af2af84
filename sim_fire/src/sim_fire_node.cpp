#include "fais/sim_fire/sim_fire_node.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/sim_fire/fire_model.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/world_codec.hpp"

namespace fais::sim_fire {

namespace {
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
const std::string kSender = "firesim";

msg::Header header(int cycle) { return transport::make_header(cycle, kSender); }
}  // namespace

struct SimFireNode::Impl {
  Impl(transport::Participant& p, SimFireNodeOptions o, StopLatch& s, std::shared_ptr<spdlog::logger> l)
      : participant(p), options(std::move(o)), stop(s), log(std::move(l)), commands(p, [this] { wake(); }),
        cycles(p, [this] { wake(); }), replies(p, [this] { wake(); }), connect(p), updates(p) {}
  void wake() { wakeup.notify(); }
  /// At most 100 ms, so stop() is seen.
  void wait_until(Clock::time_point deadline) { wakeup.wait_until(std::min(deadline, Clock::now() + 100ms)); }

  transport::Participant& participant;
  SimFireNodeOptions options;
  StopLatch& stop;
  std::shared_ptr<spdlog::logger> log;
  transport::Wakeup wakeup;  ///< before the readers, whose DDS threads notify it
  transport::Reader<msg::SimCommands> commands;
  transport::Reader<msg::KernelCycle> cycles;
  transport::Reader<msg::SimConnectReply> replies;
  transport::Writer<msg::SimConnect> connect;
  transport::Writer<msg::SimUpdate> updates;
};

SimFireNode::SimFireNode(transport::Participant& participant, SimFireNodeOptions options, StopLatch& stop,
                         std::shared_ptr<spdlog::logger> log)
    : impl_(std::make_unique<Impl>(participant, std::move(options), stop, std::move(log))) {}
SimFireNode::~SimFireNode() = default;

int SimFireNode::run() {
  Impl& n = *impl_;
  const Config config = gis::load_map_config(n.options.map_dir);
  const FireConfig fire_config = FireConfig::from(config);
  const RadiationConfig radiation = RadiationConfig::from(config);

  gis::ReceiveHooks hooks;
  hooks.keep_going = [&] { return !n.stop.stopped(); };
  const World world = gis::receive_world(n.participant, Clock::now() + 120s, hooks);
  const std::uint64_t seed = n.options.seed.value_or(world.seed);
  CacheOutcome cache;
  ViewFactors factors = load_or_compute(world.map, radiation, seed, n.options.cache_dir, &cache);
  n.log->info("view factors for {} ({} buildings): {} in {:.0f} ms{}", world.map.name, world.map.buildings.size(),
              cache.status == CacheOutcome::Status::kHit ? "cached" : "computed", cache.milliseconds,
              cache.detail.empty() ? "" : " (" + cache.detail + ")");
  FireModel model(world, fire_config, std::move(factors), seed);

  // Join: ask until the kernel answers (its reader may match after the first write).
  msg::SimConnect ask;
  ask.header(header(0));
  ask.request_id((static_cast<std::uint64_t>(::getpid()) << 32) | 2u);
  ask.name(kSender);
  n.connect.wait_for_readers(1, Clock::now() + 60s);
  n.connect.write(ask);
  for (bool joined = false; !joined;) {
    if (n.stop.stopped()) return kExitOk;
    for (const auto& r : n.replies.take()) {
      if (r.request_id() != ask.request_id()) continue;
      if (!r.accepted()) throw Error("the kernel refused the fire simulator: " + r.reason());
      joined = true;
    }
    if (!joined) n.wait_until(Clock::now() + 1s);
  }
  n.log->info("joined the kernel; {} scenario fires, {} brigades' tanks", world.scenario.fires.size(), model.brigades().size());

  for (;;) {
    if (n.stop.stopped()) return kExitOk;
    for (const auto& c : n.cycles.take()) {
      if (c.phase() == msg::CYCLE_PHASE_SHUTDOWN) {
        n.log->info("the kernel ended the run after cycle {}", c.header().cycle());
        return kExitOk;
      }
    }
    for (const msg::SimCommands& command : n.commands.take()) {
      const int cycle = static_cast<int>(command.header().cycle());
      if (cycle <= model.cycle()) continue;  // a repeat of a cycle already simulated
      for (const auto& m : command.moves()) {
        if (!m.path().empty()) model.set_brigade_position(m.agent(), m.path().front(), transport::from_wire(m.destination()));
      }
      for (const auto& x : command.extinguish()) model.add_extinguish(ExtinguishRequest{x.agent(), x.target(), x.water_l()});
      // A simulator that joined late catches up on the cycles it missed, without their actions.
      StepReport report = model.step();
      while (model.cycle() < cycle) report = model.step();
      msg::SimUpdate update;
      update.header(header(cycle));
      for (const BuildingChange& b : report.buildings) {
        msg::BuildingState s;
        s.id(b.id);
        s.fieryness(static_cast<std::uint8_t>(b.fieryness));
        s.temperature_c(b.temperature_c);
        s.fuel(b.fuel_share);
        const BuildingState* state = model.building(b.id);
        s.water_l(state != nullptr ? state->water_l : 0);
        update.buildings().push_back(s);
      }
      for (const BrigadeChange& b : report.brigades) {
        msg::BrigadeWater w;
        w.agent(b.id);
        w.water_l(b.water_l);
        update.brigades().push_back(w);
      }
      for (const ExtinguishOutcome& x : report.extinguish) {
        msg::ExtinguishResult r;
        r.agent(x.request.brigade);
        r.target(x.request.target);
        r.water_l(x.request.water_l);
        r.accepted(x.verdict == ExtinguishVerdict::kAccepted);
        r.reason(x.verdict == ExtinguishVerdict::kAccepted ? "" : to_string(x.verdict));
        update.extinguish().push_back(r);
      }
      n.updates.write(update);
      n.log->debug("cycle {}: {} buildings changed", cycle, report.buildings.size());
    }
    n.wait_until(Clock::now() + 1s);
  }
}

}  // namespace fais::sim_fire
