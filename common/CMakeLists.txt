# fais::core: ids, geometry, the world model, the road graph, config, logging and stop signals.
# Pure C++, no DDS.
fais_add_library(NAME fais_core ALIAS fais::core
  SOURCES src/geometry.cpp src/world.cpp src/config.cpp src/road_graph.cpp src/log.cpp src/stop_signal.cpp
  PRIVATE_LIBS spdlog::spdlog)

add_subdirectory(transport)
add_subdirectory(process)
