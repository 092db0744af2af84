# The launcher: fais::launch starts and stops a run's processes (used by `fais run` and the
# multi-process tests); fais_run is `./fais run`.
fais_add_library(NAME fais_launch ALIAS fais::launch
  SOURCES src/process.cpp
  PUBLIC_LIBS fais::core)
