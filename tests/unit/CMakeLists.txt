# Unit tests of the foundation: fais::core (geometry, world, config, road graph) and fais::gis_core
# (GML, scenario and cfg readers on every bundled map, bad input, the fais_map executable).
fais_add_unit_test(NAME fais_core_unit_tests
  SOURCES common/test_geometry.cpp common/test_world.cpp common/test_config.cpp common/test_road_graph.cpp
  LIBS fais::core)

fais_add_unit_test(NAME fais_gis_unit_tests
  SOURCES gis/test_gml_reader.cpp gis/test_scenario_reader.cpp gis/test_map_config.cpp
          gis/test_floors_materials.cpp gis/test_bad_input.cpp gis/test_map_road_graph.cpp
          gis/test_fais_map.cpp gis/test_server_rules.cpp gis/test_scenario_maker.cpp
  LIBS fais::gis_core)
target_compile_definitions(fais_gis_unit_tests PRIVATE FAIS_MAP_EXE="$<TARGET_FILE:fais_map>")
add_dependencies(fais_gis_unit_tests fais_map)

# fais::launch's option parsing: fault specs and the run context's command lines (issue 5).
fais_add_unit_test(NAME fais_launch_unit_tests
  SOURCES launch/test_faults_options.cpp launch/test_fork_server.cpp launch/test_process.cpp
  LIBS fais::launch fais::gis_core)
# A fork server whose children print their argv and exit with a chosen code (test_fork_server.cpp).
add_executable(fork_probe launch/fork_probe_main.cpp)
target_link_libraries(fork_probe PRIVATE fais_warnings fais::process)
target_compile_definitions(fais_launch_unit_tests PRIVATE FORK_PROBE_EXE="$<TARGET_FILE:fork_probe>")
add_dependencies(fais_launch_unit_tests fork_probe)

# fais::transport_qos: the participant recipe (loopback profile, --udp-only, --drop-data,
# --discovery-server, --flow-limit); looks at the QoS only, creates no participant.
fais_add_unit_test(NAME fais_transport_qos_unit_tests
  SOURCES common/test_participant_qos.cpp
  LIBS fais::transport)

# fais::transport's world codec: the map in parts (gis/world_part) and their reassembly.
fais_add_unit_test(NAME fais_transport_unit_tests
  SOURCES common/test_world_codec.cpp
  LIBS fais::transport fais::gis_core)
target_compile_definitions(fais_transport_unit_tests PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# fais::brigade_core: the FAIS brigade's heuristic layer on hand-made graphs (issue 12).
fais_add_unit_test(NAME fais_brigade_unit_tests
  SOURCES brigade/test_heuristic_layer.cpp brigade/test_brigade.cpp brigade/test_mrl_hull.cpp brigade/test_policies.cpp brigade/test_own_choice.cpp brigade/test_fire_search.cpp
  LIBS fais::brigade_core)

# fais::agent_core: the agents' message codec and packer (issue 12).
fais_add_unit_test(NAME fais_agent_unit_tests
  SOURCES agent/test_codec.cpp agent/test_agent_world.cpp agent/test_road_knowledge.cpp
  LIBS fais::agent_core)
fais_add_unit_test(NAME fais_brigade_node_unit_tests
  SOURCES brigade/test_brigade_node.cpp
  LIBS fais::brigade_node)
fais_add_unit_test(NAME fais_station_node_unit_tests
  SOURCES station/test_station_node.cpp
  LIBS fais::station_node)

# fais::station_core: the station's assignment against GLPK as an exact oracle (an LP solver
# independent of ours: Debian's libglpk-dev), valuation on hand-made layouts (issue 13).
find_library(GLPK_LIBRARY glpk REQUIRED)  # Debian's glpk ships no .pc file
fais_add_unit_test(NAME fais_station_unit_tests
  SOURCES station/test_assignment.cpp station/test_valuation.cpp station/test_station.cpp
  LIBS fais::station_core ${GLPK_LIBRARY})

# fais::predict: features, the dataset and its split, the FANN networks, the metrics (issue 14).
fais_add_unit_test(NAME fais_predict_unit_tests
  SOURCES predict/test_predict.cpp
  LIBS fais::predict_core)

# fais::eval_core: team names, seeds, outcomes from records, the results table and plot data.
fais_add_unit_test(NAME fais_eval_unit_tests
  SOURCES eval/test_tournament.cpp eval/test_anatomy.cpp eval/test_suite.cpp
  LIBS fais::eval_core fais::kernel_record)

# fais::teams: the one table of teams.
fais_add_unit_test(NAME fais_teams_unit_tests
  SOURCES teams/test_teams.cpp
  LIBS fais::teams)
