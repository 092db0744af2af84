# The FAIS fire station (the paper's section 5). fais::station_core, DDS-free: building value,
# the fire border's hull, agent domains, the Ipopt mission assignment, missions and their time,
# the critical section, traffic control.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(CGAL REQUIRED)
fais_add_library(NAME fais_station_core ALIAS fais::station_core
  SOURCES src/assignment.cpp src/valuation.cpp src/hull.cpp src/station.cpp
  PUBLIC_LIBS fais::core fais::agent_core fais::predict_core fais::teams
  PRIVATE_LIBS PkgConfig::IPOPT CGAL::CGAL)
# The station over DDS: missions said on the radio within its share (agent/wire.hpp).
fais_add_library(NAME fais_station_node ALIAS fais::station_node
  SOURCES src/station_node.cpp
  PUBLIC_LIBS fais::station_core fais::agent_session)
fais_add_process(NAME station SOURCES src/station_main.cpp
  LIBS fais::station_node fais::agent_session fais::gis_core CLI11::CLI11 nlohmann_json::nlohmann_json)
