// station: the fire station of a team (FAIS's, fais/station/station.hpp, or B2's) as its own
// process (fais/station/station_node.hpp). It joins the kernel as the scenario's fire station,
// builds its world model from its senses and the brigades' feedback, and each cycle says missions
// to free brigades within its share of the radio. At the end it writes a JSON report: missions
// said and left unsaid, the assignment's solve times, the critical section's cycles.
#include "fais/station/station_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"station: the FAIS fire station (valuation, domains, Ipopt mission assignment)", "station"};
  fais::station::StationNodeOptions options;
  fais::station::add_station_options(app, options);
  fais::station::StationNode node;
  fais::StopSignal signals([&](int) { node.stop(); });
  return fais::transport::guarded_main(app, argc, argv, [&] {
    node.configure(options);
    node.run();
    return 0;
  });
}
