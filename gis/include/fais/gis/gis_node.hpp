#pragma once
// The gis process's adapter: serves a loaded world over DDS (gis/map_info, gis/building,
// gis/road, gis/scenario, then gis/status READY). Every topic is reliable and transient-local
// (TopicTraits), so a process that joins at any time gets the whole map; the node therefore
// keeps its writers, and with them the samples, until stop().

#include <memory>

#include "fais/core/stop_signal.hpp"
#include "fais/core/world.hpp"
#include "fais/transport/participant.hpp"

namespace spdlog {
class logger;
}

namespace fais::gis {

class GisNode {
public:
  /// Creates the writers on `participant`; `participant` and `stop` must outlive the node.
  /// Throws TransportError.
  GisNode(transport::Participant& participant, World world, StopLatch& stop, std::shared_ptr<spdlog::logger> log);
  ~GisNode();
  GisNode(const GisNode&) = delete;
  GisNode& operator=(const GisNode&) = delete;

  /// Publishes the world, then blocks serving late joiners until the stop latch is released.
  /// Returns an exit code.
  int run();

private:
  struct Writers;
  transport::Participant& participant_;
  World world_;
  std::shared_ptr<spdlog::logger> log_;
  StopLatch& stop_;
  std::unique_ptr<Writers> writers_;
};

}  // namespace fais::gis
