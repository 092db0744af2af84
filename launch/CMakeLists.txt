# The launcher: fais::launch starts and stops a run's processes and keeps the run folder (used
# by `./fais run` and the multi-process tests); fais_run is `./fais run`.
fais_add_library(NAME fais_launch ALIAS fais::launch
  SOURCES src/process.cpp src/run.cpp src/roles.cpp src/faults.cpp
  PUBLIC_LIBS fais::core
  PRIVATE_LIBS fais::gis_node fais::transport fais::kernel_record nlohmann_json::nlohmann_json)

fais_add_process(NAME fais_run SOURCES src/run_main.cpp LIBS fais::launch fais::transport CLI11::CLI11)
# fais_run starts these from build/bin.
add_dependencies(fais_run gis kernel firesim scripted_agent)
