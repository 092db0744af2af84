#pragma once
// How every other process gets the static world: subscribe to the gis/* topics and assemble
// them (fais::transport::WorldAssembler) until the GIS's whole map has arrived.

#include <cstdint>
#include <functional>
#include <string>

#include "fais/core/world.hpp"
#include "fais/transport/endpoint.hpp"

namespace fais::gis {

struct ReceiveHooks {
  /// Called with a one-line state when something new arrived, at most every 200 ms, and once
  /// when complete.
  std::function<void(const std::string&)> progress;
  /// Asked at least every 100 ms; returning false abandons the wait (a Ctrl-C, a dead GIS)
  /// with fais::Error("cancelled: ...").
  std::function<bool()> keep_going;
};

/// Waits for the whole map and scenario. Throws TransportError naming what is missing at the
/// deadline, and fais::InputError if a sample is malformed.
World receive_world(transport::Participant& participant, transport::Deadline deadline, const ReceiveHooks& hooks = {});

}  // namespace fais::gis
