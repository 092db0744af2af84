# The GIS: fais::gis_core reads map folders (no DDS); the gis process serves them.
fais_add_library(NAME fais_gis_core ALIAS fais::gis_core
  SOURCES src/gml_reader.cpp src/scenario_reader.cpp src/map_loader.cpp
  PUBLIC_LIBS fais::core
  PRIVATE_LIBS pugixml::pugixml)

# `fais map DIR`: load, validate and summarise a map folder.
fais_add_process(NAME fais_map SOURCES src/map_main.cpp LIBS fais::gis_core)
