#include "fais/sim_fire/sim_fire_node.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/msg/firePubSubTypes.h"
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

// A checkpoint file: "FAISFCK1", the model's bytes (FireModel::save) and the CDR of the update
// sent for the model's cycle, each after its u64 length. One file, renamed into place, so a kill
// at any moment leaves either the previous checkpoint or this one.
constexpr std::string_view kCheckpointMagic = "FAISFCK1";

void write_checkpoint(const std::filesystem::path& file, const FireModel& model, msg::SimUpdate& update) {
  msg::SimUpdatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&update)());
  if (!type.serialize(&update, &payload)) throw Error(file.string() + ": cannot serialise the update of cycle " + std::to_string(model.cycle()));
  const std::string state = model.save();
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const std::uint64_t state_size = state.size();
    const std::uint64_t update_size = payload.length;
    out.write(kCheckpointMagic.data(), static_cast<std::streamsize>(kCheckpointMagic.size()));
    out.write(reinterpret_cast<const char*>(&state_size), sizeof state_size);
    out.write(state.data(), static_cast<std::streamsize>(state.size()));
    out.write(reinterpret_cast<const char*>(&update_size), sizeof update_size);
    out.write(reinterpret_cast<const char*>(payload.data), static_cast<std::streamsize>(payload.length));
    if (!out) throw Error(tmp + ": cannot write the checkpoint");
  }
  std::filesystem::rename(tmp, file);
}

/// Restores `model` from `file` and returns the update it had sent for that cycle.
msg::SimUpdate read_checkpoint(const std::filesystem::path& file, FireModel& model) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": no checkpoint to resume from");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  auto take = [&](std::size_t n, const char* what) {
    if (bytes.size() - at < n) throw InputError(file.string() + ": checkpoint truncated in the " + what);
    const std::string_view out(bytes.data() + at, n);
    at += n;
    return out;
  };
  auto take_size = [&](const char* what) {
    std::uint64_t n = 0;
    std::memcpy(&n, take(sizeof n, what).data(), sizeof n);
    return static_cast<std::size_t>(n);
  };
  if (take(kCheckpointMagic.size(), "header") != kCheckpointMagic) throw InputError(file.string() + ": not a fire simulator checkpoint");
  const std::string_view state = take(take_size("state size"), "model state");
  const std::string_view cdr = take(take_size("update size"), "update");
  model.restore(state);
  msg::SimUpdatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  msg::SimUpdate update;
  if (!type.deserialize(&payload, &update)) throw InputError(file.string() + ": the checkpoint's update does not decode");
  return update;
}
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
  const Config config = gis::load_map_config(n.options.map_dir, n.options.seed);
  const FireConfig fire_config = FireConfig::from(config);
  const RadiationConfig radiation = RadiationConfig::from(config);

  gis::ReceiveHooks hooks;
  hooks.keep_going = [&] { return !n.stop.stopped(); };
  const World world = gis::receive_world(n.participant, n.options.start_by.value_or(Clock::now() + 120s), hooks);
  const std::uint64_t seed = n.options.seed.value_or(world.seed);
  CacheOutcome cache;
  ViewFactors factors = load_or_compute(world.map, radiation, seed, n.options.cache_dir, &cache);
  n.log->info("view factors for {} ({} buildings): {} in {:.0f} ms{}", world.map.name, world.map.buildings.size(),
              cache.status == CacheOutcome::Status::kHit ? "cached" : "computed", cache.milliseconds,
              cache.detail.empty() ? "" : " (" + cache.detail + ")");
  FireModel model(world, fire_config, std::move(factors), seed);
  std::optional<msg::SimUpdate> last_update;  ///< what was sent for model.cycle(), to answer a repeat
  if (n.options.resume) {
    last_update = read_checkpoint(n.options.checkpoint_file, model);
    n.log->info("resumed from {} at cycle {}", n.options.checkpoint_file.string(), model.cycle());
  }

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
      if (cycle <= model.cycle()) {
        // A repeat of a cycle already simulated: the kernel asks again when a simulator
        // (re)joins while it waits, e.g. after this process was restarted from its checkpoint.
        if (last_update && static_cast<int>(last_update->header().cycle()) == cycle) n.updates.write(*last_update);
        continue;
      }
      for (const auto& m : command.moves()) {
        if (!m.path().empty()) model.set_brigade_position(m.agent(), m.path().front(), transport::from_wire(m.destination()));
      }
      for (const auto& x : command.extinguish()) model.add_extinguish(ExtinguishRequest{x.agent(), x.target(), x.water_l()});
      // A simulator that joined late catches up on the cycles it missed, without their actions.
      StepReport report = model.step();
      if (model.cycle() < cycle) {
        n.log->warn("cycle {}: {} cycle(s) behind after cycle {}; catching up without their actions", cycle, cycle - model.cycle(),
                    model.cycle());
      }
      std::vector<Ignition> ignitions = std::move(report.ignitions);  // the caught-up cycles' too
      while (model.cycle() < cycle) {
        report = model.step();
        ignitions.insert(ignitions.end(), report.ignitions.begin(), report.ignitions.end());
      }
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
      for (const Ignition& g : ignitions) {
        msg::IgnitionEvent e;
        e.cycle(g.cycle);
        e.building(g.building);
        e.cause(static_cast<msg::IgnitionCause>(g.cause));  // the same order (fire.idl, ignition.hpp)
        e.source(g.source);
        update.ignitions().push_back(e);
      }
      // The kernel waits for the update, not for the checkpoint: send first (the checkpoint took
      // 2.7 ms a cycle on sakae, more than the step). A kill between the two leaves the previous
      // cycle's checkpoint, and the kernel replays that cycle's commands to a rejoining simulator.
      n.updates.write(update);
      if (n.options.crash_after_update == cycle) {
        n.updates.wait_for_acknowledgments(Clock::now() + 5s);
        n.log->warn("cycle {}: crashing after the update, before the checkpoint (--crash-after-update)", cycle);
        n.log->flush();
        std::_Exit(70);
      }
      if (!n.options.checkpoint_file.empty()) write_checkpoint(n.options.checkpoint_file, model, update);
      last_update = std::move(update);
      n.log->debug("cycle {}: {} buildings changed", cycle, report.buildings.size());
    }
    n.wait_until(Clock::now() + 1s);
  }
}

}  // namespace fais::sim_fire
