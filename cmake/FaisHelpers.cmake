# Shared CMake helpers: one warnings target and thin wrappers so per-folder CMakeLists stay short.

add_library(fais_warnings INTERFACE)
target_compile_options(fais_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(FAIS_WERROR)
  target_compile_options(fais_warnings INTERFACE -Werror)
endif()

# fais_add_library(NAME <target> ALIAS <ns::name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
function(fais_add_library)
  cmake_parse_arguments(A "" "NAME;ALIAS" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${A_NAME} STATIC ${A_SOURCES})
  target_include_directories(${A_NAME} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${A_NAME} PUBLIC ${A_PUBLIC_LIBS} PRIVATE fais_warnings ${A_PRIVATE_LIBS})
  set_target_properties(${A_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(A_ALIAS)
    add_library(${A_ALIAS} ALIAS ${A_NAME})
  endif()
endfunction()

# fais_add_process(NAME <exe> SOURCES main.cpp LIBS ...): an executable is a small main over libraries.
function(fais_add_process)
  cmake_parse_arguments(A "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE fais_warnings ${A_LIBS})
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# One precompiled header shared by every test executable: catch.hpp alone is 17 000 lines, parsed
# in ~2 s per test file (0.75 s with the header precompiled, measured on a test file of one case),
# and nlohmann/json is in a third of them. Built once as fais_test_pch, with the test executables'
# flags (no -fPIC), and reused by each (target_precompile_headers REUSE_FROM).
# The test files themselves are compiled without optimisation and with line tables only: what they
# test is in the libraries, built as the build type says (-O2 -g); a test file's own code is
# assertions and set-up, and Catch's expression templates at -O2 -g cost most of its compile time
# (test_fire_model.cpp: 7.8 s at -O2 -g, 5.4 s at -O0 -g, 4.5 s at -O0 -g0, without the PCH).
set(FAIS_TEST_COMPILE_OPTIONS -O0 -g1)
function(fais_test_pch)
  if(TARGET fais_test_pch)
    return()
  endif()
  set(source ${PROJECT_BINARY_DIR}/fais_test_pch.cpp)
  if(NOT EXISTS ${source})
    file(WRITE ${source} "// The object fais_test_pch's precompiled header is built with.\n")
  endif()
  add_library(fais_test_pch OBJECT ${source})
  target_link_libraries(fais_test_pch PRIVATE fais_warnings Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_compile_definitions(fais_test_pch PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The same -O and -g as the test files, or GCC rejects the header (-Winvalid-pch says so).
  target_compile_options(fais_test_pch PRIVATE ${FAIS_TEST_COMPILE_OPTIONS})
  target_precompile_headers(fais_test_pch PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp> <algorithm> <chrono>
                            <filesystem> <map> <regex> <set> <sstream> <string> <vector>)
endfunction()

# fais_add_unit_test(NAME <exe> SOURCES ... LIBS ... [LABELS ...] [SERIAL]): Catch2 tests, one ctest
# entry per case. SERIAL: never run beside another test (multi-process DDS tests: each leases a
# domain, but running them one at a time also keeps their timing honest on 2 cores).
function(fais_add_unit_test)
  cmake_parse_arguments(A "SERIAL" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  # catch_discover_tests keeps each test's name in a CMake list: a ';' in a TEST_CASE name cuts it,
  # and ctest then runs a spec that matches no test case and passes (11 tests never ran so). Every
  # test runs with --warn NoTests, so a spec that matches nothing fails whatever cut it; this scan
  # names the culprit at configure time.
  foreach(source ${A_SOURCES})
    file(STRINGS ${source} bad REGEX "TEST_CASE\\(\"[^\"]*;")
    if(bad)
      message(FATAL_ERROR "${source}: a TEST_CASE name holds ';', which ctest cannot run (use ','): ${bad}")
    endif()
  endforeach()
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE fais_warnings ${A_LIBS} Catch2::Catch2WithMain)
  target_compile_definitions(${A_NAME} PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fais_test_pch()
  target_compile_options(${A_NAME} PRIVATE ${FAIS_TEST_COMPILE_OPTIONS})
  target_precompile_headers(${A_NAME} REUSE_FROM fais_test_pch)
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  if(A_SERIAL)
    catch_discover_tests(${A_NAME} EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${A_LABELS}" TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    catch_discover_tests(${A_NAME} EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${A_LABELS}" TIMEOUT 300)
  endif()
endfunction()

# fais_generate_idl(OUT <root> LIBRARY <target> COMMENT <text> [TYPEOBJECT] [SOURCES_OF suffix...]):
# generates idl/{common,gis,kernel,agent,fire}.idl with ONE fastddsgen call (each costs ~2.5 s of
# JVM start-up, G5) into <root>/fais/msg, so code includes "fais/msg/gis.h", and builds the
# generated .cxx files whose suffix is in SOURCES_OF (default: all) as static library <target>.
# Nothing generated is committed (STYLE 5.4). No fais_warnings: the code is not ours to fix.
function(fais_generate_idl)
  cmake_parse_arguments(A "TYPEOBJECT" "OUT;LIBRARY;COMMENT" "SOURCES_OF" ${ARGN})
  find_program(FASTDDSGEN fastddsgen REQUIRED)
  set(idl_dir ${PROJECT_SOURCE_DIR}/idl)
  set(gen_dir ${A_OUT}/fais/msg)
  set(names common gis kernel agent fire)
  set(suffixes .h .cxx PubSubTypes.h PubSubTypes.cxx)
  set(flags -replace -cs)
  if(A_TYPEOBJECT)
    list(APPEND suffixes TypeObject.h TypeObject.cxx)
    list(APPEND flags -typeobject)
  endif()
  if(NOT A_SOURCES_OF)
    set(A_SOURCES_OF .cxx PubSubTypes.cxx TypeObject.cxx)
  endif()
  set(idl_files "")
  set(outputs "")
  set(sources "")
  foreach(n ${names})
    list(APPEND idl_files ${idl_dir}/${n}.idl)
    foreach(suffix ${suffixes})
      list(APPEND outputs ${gen_dir}/${n}${suffix})
      # Headers always (so everything is generated before anything compiles), .cxx as chosen.
      if(suffix IN_LIST A_SOURCES_OF OR suffix MATCHES "\\.h$")
        list(APPEND sources ${gen_dir}/${n}${suffix})
      endif()
    endforeach()
  endforeach()
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${FASTDDSGEN} ${flags} -d ${gen_dir} -I ${idl_dir} ${idl_files}
    DEPENDS ${idl_files}
    COMMENT "${A_COMMENT}"
    VERBATIM)
  add_library(${A_LIBRARY} STATIC ${sources})
  target_include_directories(${A_LIBRARY} SYSTEM PUBLIC ${A_OUT})
  target_link_libraries(${A_LIBRARY} PUBLIC fastrtps fastcdr)
  set_target_properties(${A_LIBRARY} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# A part of the build that needs tools a run does not (the viewer, the interop tests) skips itself
# when they are missing, and leaves in the build tree the shell test that says they have come:
# launch/bootstrap.sh configures again when one passes, however they came (its own install, the
# user's apt-get or sudo, another Node.js). fais_part_built removes the part's test.
function(fais_part_skipped PART TEST)
  file(WRITE "${CMAKE_BINARY_DIR}/fais-skipped/${PART}.sh" "${TEST}\n")
endfunction()
function(fais_part_built PART)
  file(REMOVE "${CMAKE_BINARY_DIR}/fais-skipped/${PART}.sh")
endfunction()
