#include "fais/gis/world_subscriber.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>

#include "fais/core/error.hpp"
#include "fais/transport/world_codec.hpp"

namespace fais::gis {

World receive_world(transport::Participant& participant, transport::Deadline deadline, const ReceiveHooks& hooks) {
  const auto& progress = hooks.progress;
  // The map in parts, not per entity (idl/gis.idl): tens of samples per late joiner, not thousands.
  // One wakeup for four readers; declared first so the readers, whose DDS threads call `wake`,
  // are destroyed before it.
  transport::Wakeup wakeup;
  auto wake = [&] { wakeup.notify(); };
  transport::Reader<msg::GisStatus> status(participant, wake);
  transport::Reader<msg::MapInfo> info(participant, wake);
  transport::Reader<msg::WorldPart> parts(participant, wake);
  transport::Reader<msg::Scenario> scenario(participant, wake);

  transport::WorldAssembler assembler;
  auto last_progress = transport::Clock::now() - std::chrono::seconds(1);
  for (;;) {
    for (auto& s : status.take()) assembler.add(s);
    for (auto& s : info.take()) assembler.add(s);
    for (auto& s : parts.take()) assembler.add(s);
    for (auto& s : scenario.take()) assembler.add(s);
    const bool done = assembler.complete();
    if (progress && (done || transport::Clock::now() - last_progress >= std::chrono::milliseconds(200))) {
      progress(assembler.progress());
      last_progress = transport::Clock::now();
    }
    if (done) return assembler.world();

    if (hooks.keep_going && !hooks.keep_going()) throw Error("cancelled while receiving the map: " + assembler.progress());
    if (transport::Clock::now() >= deadline) {
      throw TransportError("no complete map from the gis before the deadline: " + assembler.progress());
    }
    wakeup.wait_until(std::min(deadline, transport::Clock::now() + std::chrono::milliseconds(100)));
  }
}

}  // namespace fais::gis
