#include "fais/gis/gis_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "fais/core/error.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/world_codec.hpp"

namespace fais::gis {

namespace {
const std::string kSender(transport::kGisSender);
}

struct GisNode::Writers {
  explicit Writers(transport::Participant& p) : map_info(p), parts(p), buildings(p), roads(p), scenario(p), status(p) {}
  transport::Writer<msg::MapInfo> map_info;
  transport::Writer<msg::WorldPart> parts;
  transport::Writer<msg::Building> buildings;
  transport::Writer<msg::Road> roads;
  transport::Writer<msg::Scenario> scenario;
  transport::Writer<msg::GisStatus> status;
};

GisNode::GisNode(transport::Participant& participant, World world, StopLatch& stop, std::shared_ptr<spdlog::logger> log)
    : participant_(participant), world_(std::move(world)), log_(std::move(log)), stop_(stop),
      writers_(std::make_unique<Writers>(participant)) {}

GisNode::~GisNode() = default;

int GisNode::run() {
  const auto t0 = std::chrono::steady_clock::now();
  auto write = [&](bool ok, const char* topic, EntityId id) {
    if (!ok) throw TransportError(std::string("gis: cannot write ") + topic + " sample " + std::to_string(id));
  };
  // Status last: a reader that sees READY knows how many buildings and roads to wait for.
  write(writers_->map_info.write(transport::map_info_to_wire(world_, kSender)), "gis/map_info", kNoEntity);
  const std::vector<msg::WorldPart> parts = transport::world_parts(world_, kSender);
  for (const msg::WorldPart& p : parts) write(writers_->parts.write(p), "gis/world_part", static_cast<EntityId>(p.index()));
  // The same samples one by one, for tools: encoded once, in the parts.
  for (const msg::WorldPart& p : parts) {
    for (const msg::Building& b : p.buildings()) write(writers_->buildings.write(b), "gis/building", b.id());
    for (const msg::Road& r : p.roads()) write(writers_->roads.write(r), "gis/road", r.id());
  }
  write(writers_->scenario.write(transport::scenario_to_wire(world_.scenario, kSender)), "gis/scenario", kNoEntity);
  write(writers_->status.write(transport::ready_status(world_, parts)), "gis/status", kNoEntity);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  log_->info("serving map {} on domain {}: {} buildings, {} roads in {} parts, {} agents (published in {:.1f} ms)", world_.map.name,
             participant_.domain(), world_.map.buildings.size(), world_.map.roads.size(), parts.size(), world_.scenario.agents.size(), ms);

  stop_.wait();
  log_->info("stopping");
  return kExitOk;
}

}  // namespace fais::gis
