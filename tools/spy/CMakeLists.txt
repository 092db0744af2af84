# fais_spy: a generic DDS spy of a running FAIS system (`fais_spy list`, `fais_spy echo TOPIC`).
#
# It decodes any topic through DynamicTypes, so it needs TypeObjects: the IDL is generated a
# second time, WITH -typeobject, for the spy alone (idl/CMakeLists.txt says why fais::msgs has
# none). Those classes have the same names as fais::msgs' without TypeObjects, so the spy links
# neither fais::msgs nor fais::transport (an ODR clash); its participant QoS comes from
# fais::transport_qos, the recipe every FAIS participant uses.
#
# Only the TypeObject sources are compiled: the spy reads through DynamicData and never uses the
# generated classes or their PubSubTypes.
fais_generate_idl(OUT ${CMAKE_CURRENT_BINARY_DIR}/generated LIBRARY fais_spy_types TYPEOBJECT SOURCES_OF TypeObject.cxx
  COMMENT "fastddsgen -typeobject (for fais_spy)")

fais_add_process(NAME fais_spy
  SOURCES main.cpp cli.cpp discovery.cpp list.cpp echo.cpp dynamic_json.cpp type_registry.cpp
  LIBS fais_spy_types fais::transport_qos CLI11::CLI11 nlohmann_json::nlohmann_json fastrtps)

if(BUILD_TESTING)
  # The spy against a running system (gis, kernel, firesim, one scripted brigade on maps/test).
  fais_add_unit_test(NAME fais_spy_e2e_tests
    SOURCES ${PROJECT_SOURCE_DIR}/tests/e2e/test_spy.cpp
    LIBS fais::launch nlohmann_json::nlohmann_json
    LABELS e2e SERIAL)
  target_include_directories(fais_spy_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(fais_spy_e2e_tests PRIVATE
    FAIS_SPY_EXE="$<TARGET_FILE:fais_spy>" FAIS_GIS_EXE="$<TARGET_FILE:gis>" FAIS_KERNEL_EXE="$<TARGET_FILE:kernel>"
    FAIS_FIRESIM_EXE="$<TARGET_FILE:firesim>" FAIS_SCRIPTED_AGENT_EXE="$<TARGET_FILE:scripted_agent>")
  add_dependencies(fais_spy_e2e_tests fais_spy gis kernel firesim scripted_agent)
endif()
