# Multi-process tests: the real executables over real DDS, on a private domain per test, with the
# loopback-only profile. map_check is the separate subscriber process of the GIS test.
add_executable(map_check map_check_main.cpp)
target_include_directories(map_check PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(map_check PRIVATE fais_warnings fais::gis_node CLI11::CLI11)

fais_add_unit_test(NAME fais_e2e_tests
  SOURCES test_gis_serves_map.cpp test_network_safety.cpp test_fais_run.cpp test_scenario_tool.cpp
  LIBS fais::launch fais::kernel_record fais::gis_core nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_e2e_tests PRIVATE
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_MAP_CHECK_EXE="$<TARGET_FILE:map_check>" FAIS_RUN_EXE="$<TARGET_FILE:fais_run>"
  FAIS_SCENARIO_EXE="$<TARGET_FILE:fais_scenario>")
add_dependencies(fais_e2e_tests gis map_check fais_run fais_scenario)

# scripted_agent (agents/scripted) is the kernel tests' agent process (random legal walks, voice
# and radio, forgeries).
# The kernel's multi-process tests: gis, kernel and scripted_agent processes on sakae; they read
# the run record and replay the comms model and the traffic model in-process.
fais_add_unit_test(NAME fais_kernel_e2e_tests
  SOURCES test_kernel_run.cpp test_kernel_faults.cpp
  LIBS fais::launch fais::kernel_record fais::kernel_comms fais::kernel_traffic fais::gis_core nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_kernel_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_kernel_e2e_tests PRIVATE
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>" FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
add_dependencies(fais_kernel_e2e_tests gis kernel scripted_agent)

# The fire simulator in a run (gis, kernel, firesim, a spraying scripted brigade) and standalone.
fais_add_unit_test(NAME fais_firesim_e2e_tests
  SOURCES test_firesim_run.cpp
  LIBS fais::launch fais::kernel_record
  LABELS e2e SERIAL)
target_include_directories(fais_firesim_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_firesim_e2e_tests PRIVATE
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>" FAIS_FIRESIM_EXE="$<TARGET_FILE:firesim>"
  FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
add_dependencies(fais_firesim_e2e_tests gis kernel firesim scripted_agent)

# Fault injection through `fais run` (issue 5): transport loss, channel noise, a killed and
# restarted fire simulator, each against the same seed's run without the fault; and the flow
# controller on agents' commands.
fais_add_unit_test(NAME fais_faults_e2e_tests
  SOURCES test_faults.cpp test_flow_limit.cpp
  LIBS fais::launch fais::kernel_record fais::kernel_comms fais::gis_core fais::transport nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_faults_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_faults_e2e_tests PRIVATE FAIS_RUN_EXE="$<TARGET_FILE:fais_run>"
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>" FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
add_dependencies(fais_faults_e2e_tests fais_run)

# Across hosts (network namespaces of the test's own, on a private bridge): fais run with
# --remote on h1, fais node on h2 and h3, by multicast and through a discovery server, against
# the same seed's run on one host. Needs root (ip netns).
fais_add_unit_test(NAME fais_multihost_e2e_tests
  SOURCES test_multihost.cpp
  LIBS fais::launch fais::kernel_record fais::gis_core nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_multihost_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# kernel_run.hpp (sakae's scenario helpers) names the single executables too.
target_compile_definitions(fais_multihost_e2e_tests PRIVATE FAIS_RUN_EXE="$<TARGET_FILE:fais_run>" FAIS_NODE_EXE="$<TARGET_FILE:fais_node>"
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>" FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
add_dependencies(fais_multihost_e2e_tests fais_run fais_node)

# What tshark sees of a run (--udp-only, in a namespace of the test's own): our topic and type
# names from discovery, and user DATA on those topics.
fais_add_unit_test(NAME fais_tshark_e2e_tests
  SOURCES test_tshark.cpp
  LIBS fais::launch nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_tshark_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_tshark_e2e_tests PRIVATE FAIS_RUN_EXE="$<TARGET_FILE:fais_run>")
add_dependencies(fais_tshark_e2e_tests fais_run)

# A team of processes (issue 11): per-agent senses on the wire and in a DDS tool; 60 brigades
# on kobe in lockstep, deterministic, loopback only (strace).
fais_add_unit_test(NAME fais_team_e2e_tests
  SOURCES test_team.cpp
  LIBS fais::launch fais::kernel_record nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_team_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_team_e2e_tests PRIVATE FAIS_RUN_EXE="$<TARGET_FILE:fais_run>" FAIS_SPY_EXE="$<TARGET_FILE:fais_spy>")
add_dependencies(fais_team_e2e_tests fais_run fais_spy)

# The FAIS brigade as a team (issue 12): 48 brigade processes on sakae against nobody.
fais_add_unit_test(NAME fais_brigade_e2e_tests
  SOURCES test_brigade_team.cpp
  LIBS fais::launch fais::kernel_record nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_brigade_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_brigade_e2e_tests PRIVATE FAIS_RUN_EXE="$<TARGET_FILE:fais_run>")
add_dependencies(fais_brigade_e2e_tests fais_run brigade station)

# The FAIS station with its brigades, killed and restarted (issue 13).
fais_add_unit_test(NAME fais_station_e2e_tests
  SOURCES test_station_team.cpp
  LIBS fais::launch fais::kernel_record fais::gis_core nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_station_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_station_e2e_tests PRIVATE FAIS_RUN_EXE="$<TARGET_FILE:fais_run>")
add_dependencies(fais_station_e2e_tests fais_run brigade station)

# `./fais eval` (issue 15): a two-team tournament on the test map, its table from the records, a
# plot, and a second call that reads the runs instead of running them.
fais_add_unit_test(NAME fais_eval_e2e_tests
  SOURCES test_eval.cpp
  LIBS fais::launch nlohmann_json::nlohmann_json
  LABELS e2e SERIAL)
target_include_directories(fais_eval_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_eval_e2e_tests PRIVATE FAIS_EVAL_EXE="$<TARGET_FILE:fais_eval>")
add_dependencies(fais_eval_e2e_tests fais_eval)
