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

# fais_add_unit_test(NAME <exe> SOURCES ... LIBS ... [LABELS ...] [SERIAL]): Catch2 tests, one ctest
# entry per case. SERIAL: never run beside another test (multi-process DDS tests: each leases a
# domain, but running them one at a time also keeps their timing honest on 2 cores).
function(fais_add_unit_test)
  cmake_parse_arguments(A "SERIAL" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE fais_warnings ${A_LIBS} Catch2::Catch2WithMain)
  target_compile_definitions(${A_NAME} PRIVATE FAIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  if(A_SERIAL)
    catch_discover_tests(${A_NAME} PROPERTIES LABELS "${A_LABELS}" TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    catch_discover_tests(${A_NAME} PROPERTIES LABELS "${A_LABELS}" TIMEOUT 300)
  endif()
endfunction()
