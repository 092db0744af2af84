#include "fais/station/station_node.hpp"

namespace fais::station {

StationCommand to_command(EntityId me, int cycle, const std::vector<agent::Mission>& missions, const agent::Channels& channels,
                          bool subscribe) {
  StationCommand out{agent::rest_command(me, cycle, "station"), {}};
  std::vector<agent::Record> records(missions.begin(), missions.end());
  // Last, and every cycle: that the station is there. Brigades that hear nothing from it for a
  // while assign themselves (brigade.hpp, local_assignment).
  records.emplace_back(agent::AgentReport{me, me, 0, 10000, 0, agent::Activity::kIdle, kNoEntity, cycle});
  // A centre's voice is dropped by the kernel (rcrs-model.md 4): missions go by radio only.
  agent::Channels radio_only = channels;
  radio_only.voice.channel = -1;
  for (const std::size_t i : agent::say(out.command, records, radio_only, subscribe)) {
    if (i < missions.size()) out.unsent.push_back(missions[i]);
  }
  return out;
}

}  // namespace fais::station
