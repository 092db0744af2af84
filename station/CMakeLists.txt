# The FAIS fire station (the paper's section 5).
# fais::mission_core, DDS-free and light (CGAL's hull, no Ipopt, no FANN): building value, the fire
# border's hull, agent domains, the allocators (FAIS's, B2's), the exact min-cost flow, missions
# and their time, the critical section, traffic control. The station and each FAIS brigade
# planning alone run it.
find_package(CGAL REQUIRED)
fais_add_library(NAME fais_mission_core ALIAS fais::mission_core
  SOURCES src/mission_planner.cpp src/fais_allocator.cpp src/sample_allocator.cpp src/min_cost_flow.cpp
          src/valuation.cpp src/hull.cpp
  PUBLIC_LIBS fais::core fais::agent_core fais::teams
  PRIVATE_LIBS CGAL::CGAL)
# fais::station_core: the station's own world model over the planner, the FANN forecast and the
# Ipopt LP as the assignment's solver.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
fais_add_library(NAME fais_station_core ALIAS fais::station_core
  SOURCES src/lp_assigner.cpp src/station.cpp
  PUBLIC_LIBS fais::mission_core fais::predict_core
  PRIVATE_LIBS PkgConfig::IPOPT)
# The station over DDS: missions said on the radio within its share (agent/wire.hpp); StationNode
# is the whole process (configure, run, stop, its report), station_main.cpp parses and calls it.
fais_add_library(NAME fais_station_node ALIAS fais::station_node
  SOURCES src/station_node.cpp
  PUBLIC_LIBS fais::station_core fais::agent_session CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE_LIBS fais::gis_core)
fais_add_process(NAME station SOURCES src/station_main.cpp LIBS fais::station_node)
