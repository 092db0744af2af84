# fais::core: ids, geometry, the world model, the road graph and config. Pure C++, no DDS.
fais_add_library(NAME fais_core ALIAS fais::core
  SOURCES src/geometry.cpp src/world.cpp src/config.cpp src/road_graph.cpp)

add_subdirectory(transport)
