# `fais bench`: speed figures printed by commands, never asserted in tests.
fais_add_process(NAME fais_bench SOURCES bench_main.cpp bench_kernel.cpp bench_firesim.cpp bench_faults.cpp bench_scale.cpp bench_brigade.cpp bench_assign.cpp bench_predict.cpp
  LIBS fais::station_core fais::predict_core fais::gis_core fais::kernel_core fais::kernel_record fais::sim_fire_core fais::launch nlohmann_json::nlohmann_json)
target_compile_definitions(fais_bench PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>")
add_dependencies(fais_bench gis kernel fais_run)
# `fais bench kernel` and `faults` run scripted agents (agents/scripted).
target_compile_definitions(fais_bench PRIVATE FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
add_dependencies(fais_bench scripted_agent)
# `fais bench brigade` times a clock probe as the agents time their thinking: the header only
# (agent/think_times.hpp), not the DDS session behind it.
target_include_directories(fais_bench PRIVATE ${PROJECT_SOURCE_DIR}/agents/session/include)
