# `fais bench`: speed figures printed by commands, never asserted in tests.
fais_add_process(NAME fais_bench SOURCES bench_main.cpp bench_kernel.cpp bench_firesim.cpp
  LIBS fais::gis_core fais::kernel_core fais::sim_fire_core fais::launch)
target_compile_definitions(fais_bench PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>")
add_dependencies(fais_bench gis kernel)
# `fais bench kernel` runs scripted agents, the kernel tests' agent process; it exists only when
# the tests are built (tests/ is added before bench/, so the target is known here).
if(TARGET scripted_agent)
  target_compile_definitions(fais_bench PRIVATE FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
  add_dependencies(fais_bench scripted_agent)
endif()
