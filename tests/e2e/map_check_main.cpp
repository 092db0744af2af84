// map_check: a separate subscriber process for the e2e tests. It loads the same map folder from
// the files, receives the map over DDS from the gis process, and compares the two field by field.
// Exit 0 when equal, 1 with every difference (at most 20 lines) when not, 2 on bad flags.
#include <chrono>
#include <iostream>

#include "fais/core/stop_signal.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/transport/node_flags.hpp"
#include "world_diff.hpp"

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"map_check: receive the map over DDS and compare it with the files", "map_check"};
  std::filesystem::path map_dir;
  int timeout_s = 60;
  fais::transport::NodeFlags flags;
  app.add_option("--map", map_dir, "map folder the gis serves")->required();
  app.add_option("--timeout", timeout_s, "seconds to wait for the whole map");
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    const fais::World expected = fais::gis::load_map_folder(map_dir);
    fais::transport::Participant participant(flags.participant("map_check"));
    fais::gis::ReceiveHooks hooks;
    hooks.keep_going = [&] { return !stop.stopped(); };
    const auto t0 = std::chrono::steady_clock::now();
    const fais::World got =
        fais::gis::receive_world(participant, fais::transport::deadline_in(std::chrono::seconds(timeout_s)), hooks);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const auto differences = fais_test::WorldDiff::of(expected, got);
    for (std::size_t i = 0; i < std::min<std::size_t>(differences.size(), 20); ++i) std::cout << differences[i] << "\n";
    if (!differences.empty()) {
      std::cout << "map_check: " << differences.size() << " difference(s)\n";
      return fais::kExitRuntimeError;
    }
    for (const auto& w : participant.discovered_writers()) {
      if (w.announces_type_information) {
        std::cout << "map_check: writer on " << w.topic << " announces TypeInformation (Cyclone DDS would reject it)\n";
        return fais::kExitRuntimeError;
      }
    }
    std::cout << "map_check: OK " << got.map.name << ": " << got.map.buildings.size() << " buildings, "
              << got.map.roads.size() << " roads, " << got.scenario.agents.size() << " agents equal in every field ("
              << static_cast<int>(ms) << " ms)\n";
    return fais::kExitOk;
  });
}
