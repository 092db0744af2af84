# The FAIS fire station (the paper's section 5). fais::station_core, DDS-free: building value,
# the fire border's hull, agent domains, the Ipopt mission assignment, missions and their time,
# the critical section, traffic control.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
fais_add_library(NAME fais_station_core ALIAS fais::station_core
  SOURCES src/assignment.cpp
  PUBLIC_LIBS fais::core fais::agent_core
  PRIVATE_LIBS PkgConfig::IPOPT)
