# The launcher: fais::launch starts and stops a run's processes and keeps the run folder (used
# by `./fais run` and the multi-process tests); fais_run is `./fais run`.
fais_add_library(NAME fais_launch ALIAS fais::launch
  SOURCES src/run.cpp src/roles.cpp src/faults.cpp src/record_folder.cpp
  PUBLIC_LIBS fais::core fais::gis_core fais::process fais::teams nlohmann_json::nlohmann_json
  PRIVATE_LIBS fais::gis_node fais::transport fais::kernel_record fais::kernel_comms fais::kernel_core nlohmann_json::nlohmann_json)

fais_add_process(NAME fais_run SOURCES src/run_main.cpp LIBS fais::launch fais::transport CLI11::CLI11)
# fais_run starts these from build/bin.
add_dependencies(fais_run gis kernel firesim scripted_agent brigade station)

# fais_node is `./fais node`: the firesim and agents of a run started elsewhere (fais run --remote).
target_sources(fais_launch PRIVATE src/node.cpp)
fais_add_process(NAME fais_node SOURCES src/node_main.cpp LIBS fais::launch fais::transport CLI11::CLI11)
# fais_node starts these from build/bin.
add_dependencies(fais_node firesim scripted_agent brigade station)

# The bootstrap's package check (one dpkg-query for the lot): an installed package is not named,
# one that does not exist is.
add_test(NAME "bootstrap: names the missing packages only"
  COMMAND bash -c "source '${PROJECT_SOURCE_DIR}/launch/bootstrap.sh' && FAIS_PACKAGES=(bash fais-no-such-package coreutils) && test \"$(fais_missing_packages)\" = fais-no-such-package")
set_tests_properties("bootstrap: names the missing packages only" PROPERTIES LABELS unit TIMEOUT 30)
