# fais_spy: a generic DDS spy of a running FAIS system (`fais_spy list`, `fais_spy echo TOPIC`).
#
# It decodes any topic through DynamicTypes, so it needs TypeObjects: the IDL is generated a
# second time, WITH -typeobject, for the spy alone (idl/CMakeLists.txt says why fais::msgs has
# none). Those classes have the same names as fais::msgs' without TypeObjects, so the spy links
# neither fais::msgs nor fais::transport (an ODR clash); its participant QoS comes from
# fais::transport_qos, the recipe every FAIS participant uses.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(spy_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(spy_gen_dir ${spy_gen_root}/fais/msg)
set(spy_idl_names common gis kernel agent fire)
set(spy_idl_files "")
set(spy_gen_files "")
set(spy_type_objects "")
foreach(n ${spy_idl_names})
  list(APPEND spy_idl_files ${PROJECT_SOURCE_DIR}/idl/${n}.idl)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx TypeObject.h TypeObject.cxx)
    list(APPEND spy_gen_files ${spy_gen_dir}/${n}${suffix})
  endforeach()
  list(APPEND spy_type_objects ${spy_gen_dir}/${n}TypeObject.cxx)
endforeach()

# One call: each costs ~2.5 s of JVM start-up (G5).
add_custom_command(OUTPUT ${spy_gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${spy_gen_dir}
  COMMAND ${FASTDDSGEN} -replace -cs -typeobject -d ${spy_gen_dir} -I ${PROJECT_SOURCE_DIR}/idl ${spy_idl_files}
  DEPENDS ${spy_idl_files}
  COMMENT "fastddsgen -typeobject (for fais_spy): ${spy_idl_names}"
  VERBATIM)

# Only the TypeObject sources: the spy reads through DynamicData and never uses the generated
# classes or their PubSubTypes. No fais_warnings: generated code.
add_library(fais_spy_types STATIC ${spy_type_objects})
target_include_directories(fais_spy_types SYSTEM PUBLIC ${spy_gen_root})
target_link_libraries(fais_spy_types PUBLIC fastrtps fastcdr)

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
