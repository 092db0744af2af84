# The GIS: fais::gis_core reads map folders (no DDS); fais::gis_node serves a world over DDS and
# receives it in every other process; `gis` is the process.
fais_add_library(NAME fais_gis_core ALIAS fais::gis_core
  SOURCES src/gml_reader.cpp src/scenario_reader.cpp src/map_loader.cpp src/scenario_maker.cpp
  PUBLIC_LIBS fais::core
  PRIVATE_LIBS pugixml::pugixml)

fais_add_library(NAME fais_gis_node ALIAS fais::gis_node
  SOURCES src/gis_node.cpp src/world_subscriber.cpp
  PUBLIC_LIBS fais::gis_core fais::transport spdlog::spdlog)

fais_add_process(NAME gis SOURCES src/gis_main.cpp LIBS fais::gis_node CLI11::CLI11)

# `fais map DIR`: load, validate and summarise a map folder.
fais_add_process(NAME fais_map SOURCES src/map_main.cpp LIBS fais::gis_core)

