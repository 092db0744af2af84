# A tournament (issue 15): fais::eval_core turns team names into `fais run` options and runs'
# records into the results table and plot data (no DDS, no processes; unit-tested); fais_eval is
# `./fais eval`, which runs every team on every map and seed as child `fais run`s.
fais_add_library(NAME fais_eval_core ALIAS fais::eval_core
  SOURCES src/tournament.cpp
  PUBLIC_LIBS fais::core fais::teams
  PRIVATE_LIBS fais::kernel_record nlohmann_json::nlohmann_json)
fais_add_process(NAME fais_eval SOURCES src/eval_main.cpp
  LIBS fais::eval_core fais::gis_core fais::process CLI11::CLI11)
# fais_eval starts fais_run from build/bin, which starts the rest.
add_dependencies(fais_eval fais_run)
