cmake_minimum_required(VERSION 3.25)
project(fais VERSION 0.1.0 LANGUAGES C CXX)

# FAIS: the fire-fighting multi-agent system of "A Hybrid Three Layer Architecture for Fire Agent
# Management in Rescue Simulation Environment" (team Arian), with its world, as DDS processes.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FAIS_WERROR "Treat warnings as errors (CI)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# CTest must come before find_package(CGAL): CGAL's test helper forces BUILD_TESTING off
# (../shared/reference/toolchain.md, G1).
include(CTest)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# pugixml: a fast DOM parser with byte offsets, which is what error messages need to name the
# line of a fault in a 9 MB GML file; Debian ships it as libpugixml-dev.
find_package(pugixml REQUIRED)
# nlohmann-json: run records (run.json) and JSON lines; a correct, well-kept JSON writer beats
# hand-escaping strings (Debian: nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
# Eigen: the B0 baseline's K-means sectors (and later the station's linear algebra).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FaisHelpers)
include(Catch)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(gis)
add_subdirectory(kernel)
add_subdirectory(sim_fire)
add_subdirectory(agents)
add_subdirectory(brigade)
add_subdirectory(station)
add_subdirectory(predict)
add_subdirectory(launch)
add_subdirectory(eval)
add_subdirectory(tools)
add_subdirectory(viewer)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
