# The FAIS fire brigade (the paper's section 4). fais::brigade_core is its DDS-free heuristic
# layer so far: path planning over the roads that may be open, collision detection, and the
# injury and water pre-emptions. The decision and core layers, the node and the `brigade`
# process come next (issue 12).
fais_add_library(NAME fais_brigade_core ALIAS fais::brigade_core
  SOURCES src/road_knowledge.cpp src/collision_detector.cpp src/urges.cpp src/brigade.cpp src/core_rules.cpp
  PUBLIC_LIBS fais::core fais::agent_core)
