# The FAIS fire brigade (the paper's section 4). fais::brigade_core: its DDS-free three layers.
fais_add_library(NAME fais_brigade_core ALIAS fais::brigade_core
  SOURCES src/collision_detector.cpp src/urges.cpp src/moves.cpp src/brigade_config.cpp src/brigade.cpp src/fais_policy.cpp src/core_rules.cpp src/policy.cpp
          src/sample_nearest.cpp src/sectors.cpp src/fire_search.cpp src/mrl_hull.cpp src/mrl_hull_policy.cpp
  PUBLIC_LIBS fais::core fais::agent_core fais::mission_core
  PRIVATE_LIBS Eigen3::Eigen)
# The brigade over DDS: kernel/sense in, agent/command out, feedback packed to comms.cfg.
# BrigadeNode: the whole process (configure, run, stop, its report); brigade_main.cpp parses and calls it.
fais_add_library(NAME fais_brigade_node ALIAS fais::brigade_node
  SOURCES src/brigade_node.cpp
  PUBLIC_LIBS fais::brigade_core fais::agent_session CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE_LIBS fais::gis_core)
fais_add_process(NAME brigade SOURCES src/brigade_main.cpp LIBS fais::brigade_node)
