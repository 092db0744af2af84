# Multi-process tests: the real executables over real DDS, on a private domain per test, with the
# loopback-only profile. map_check is the separate subscriber process of the GIS test.
add_executable(map_check map_check_main.cpp)
target_include_directories(map_check PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(map_check PRIVATE fais_warnings fais::gis_node CLI11::CLI11)

fais_add_unit_test(NAME fais_e2e_tests
  SOURCES test_gis_serves_map.cpp test_network_safety.cpp test_fais_run.cpp
  LIBS fais::launch fais::kernel_record nlohmann_json::nlohmann_json
  LABELS e2e)
target_include_directories(fais_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fais_e2e_tests PRIVATE
  FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_MAP_CHECK_EXE="$<TARGET_FILE:map_check>" FAIS_RUN_EXE="$<TARGET_FILE:fais_run>")
add_dependencies(fais_e2e_tests gis map_check fais_run)

# scripted_agent: the kernel tests' agent process (random legal walks, voice and radio, forgeries).
add_executable(scripted_agent scripted_agent_main.cpp)
target_link_libraries(scripted_agent PRIVATE fais_warnings fais::gis_node CLI11::CLI11 nlohmann_json::nlohmann_json)
