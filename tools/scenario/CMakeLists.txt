# `fais scenario --map DIR --seed S`: a scenario made for a map (issue 15). Its own place because
# --fire-at-jam-site reads the kernel's traffic model: it links the gis and that model only, so
# no arrow of the house runs from the gis up to the kernel.
fais_add_library(NAME fais_scenario_tools ALIAS fais::scenario_tools
  SOURCES src/jam_site.cpp
  PUBLIC_LIBS fais::core
  PRIVATE_LIBS fais::kernel_traffic)
fais_add_process(NAME fais_scenario SOURCES src/scenario_main.cpp LIBS fais::scenario_tools fais::gis_core CLI11::CLI11)
