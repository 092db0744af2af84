# `fais bench`: speed figures printed by commands, never asserted in tests.
fais_add_process(NAME fais_bench SOURCES bench_main.cpp LIBS fais::gis_core)
target_compile_definitions(fais_bench PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
