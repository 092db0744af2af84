# A tournament (issue 15): fais::eval_core turns team names into `fais run` options and runs'
# records into the results table and plot data (tournament.hpp, no DDS, no processes;
# unit-tested), and schedules the runs as child `fais run`s (scheduler.hpp); fais_eval is
# `./fais eval`, a small main over it.
fais_add_library(NAME fais_eval_core ALIAS fais::eval_core
  SOURCES src/tournament.cpp src/scheduler.cpp src/anatomy.cpp
  PUBLIC_LIBS fais::core fais::teams fais::gis_core CLI11::CLI11
  PRIVATE_LIBS fais::kernel_record fais::kernel_core fais::process nlohmann_json::nlohmann_json)
fais_add_process(NAME fais_eval SOURCES src/eval_main.cpp
  LIBS fais::eval_core CLI11::CLI11)
# fais_eval starts fais_run from build/bin, which starts the rest.
add_dependencies(fais_eval fais_run)
# `./fais report RUN`: the anatomy of a run from its record (anatomy.hpp).
fais_add_process(NAME fais_report SOURCES src/report_main.cpp
  LIBS fais::eval_core CLI11::CLI11 nlohmann_json::nlohmann_json)
