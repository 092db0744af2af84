# The fire simulator: fais::sim_fire_core is the ResQ Freiburg fire model with no DDS (view
# factors with their cache, the building/air/radiation/water model, tanks and extinguish rules);
# fais::sim_fire_node binds it to the kernel's topics; `firesim` is the process (also standalone).
fais_add_library(NAME fais_sim_fire_radiation ALIAS fais::sim_fire_radiation SOURCES src/view_factors.cpp
  PUBLIC_LIBS fais::core)
fais_add_library(NAME fais_sim_fire_core ALIAS fais::sim_fire_core SOURCES src/fire_model.cpp src/fire_standalone.cpp src/ignition.cpp
  PUBLIC_LIBS fais::sim_fire_radiation)

fais_add_library(NAME fais_sim_fire_standalone ALIAS fais::sim_fire_standalone SOURCES src/standalone.cpp
  PUBLIC_LIBS fais::sim_fire_core PRIVATE_LIBS fais::gis_core)
fais_add_library(NAME fais_sim_fire_node ALIAS fais::sim_fire_node SOURCES src/sim_fire_node.cpp
  PUBLIC_LIBS fais::sim_fire_core fais::gis_node PRIVATE_LIBS spdlog::spdlog)
fais_add_process(NAME firesim SOURCES src/firesim_main.cpp
  LIBS fais::sim_fire_node fais::sim_fire_standalone CLI11::CLI11)
