# fais_view: replays a run's record in the browser (issue 15). fais::view_core reads a run folder
# into the page's JSON, and holds what live mode has seen of a running system (LiveState, no DDS);
# fais::view_live feeds that from DDS (fais view --live); fais_view serves either with the page
# on 127.0.0.1; the page is bundled here
# from viewer/web with esbuild, from npm packages installed into the build dir (nothing is fetched
# when the page runs, nothing generated is committed).
pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)  # Debian's libcpp-httplib-dev has no CMake config

find_program(FAIS_NPM npm)
find_program(FAIS_NODE node)
if(NOT FAIS_NPM OR NOT FAIS_NODE OR NOT HTTPLIB_FOUND)
  # A run needs none of it: `./fais run` installs only what a run needs; once they are there
  # (`./fais view` and `./fais test` install them) the bootstrap configures again.
  message(STATUS "viewer: not built: it needs node, npm and cpp-httplib (Debian: apt-get install nodejs npm libcpp-httplib-dev; "
                 "./fais view installs them). Found node='${FAIS_NODE}', npm='${FAIS_NPM}', cpp-httplib: ${HTTPLIB_FOUND}.")
  fais_part_skipped(viewer "command -v node && command -v npm && pkg-config --exists cpp-httplib")
  return()
endif()
fais_part_built(viewer)

fais_add_library(NAME fais_view_core ALIAS fais::view_core
  SOURCES src/replay.cpp src/live_state.cpp
  PUBLIC_LIBS fais::core fais::kernel_record nlohmann_json::nlohmann_json
  PRIVATE_LIBS fais::gis_core fais::kernel_core)

# Live mode's DDS side, apart so that fais::view_core (and the replay path) stays DDS-free.
fais_add_library(NAME fais_view_live ALIAS fais::view_live
  SOURCES src/live.cpp
  PUBLIC_LIBS fais::view_core fais::transport
  PRIVATE_LIBS fais::gis_node)

# npm ci from the committed lock into the build dir, with its cache there too.
set(FAIS_VIEW_NPM_DIR ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(npm_stamp ${FAIS_VIEW_NPM_DIR}/npm-ci.stamp)
add_custom_command(OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FAIS_VIEW_NPM_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${FAIS_VIEW_NPM_DIR}
  COMMAND ${FAIS_NPM} ci --no-audit --no-fund --cache ${CMAKE_CURRENT_BINARY_DIR}/npm-cache
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${FAIS_VIEW_NPM_DIR}
  COMMENT "viewer: npm ci (esbuild, uPlot, playwright-core) into ${FAIS_VIEW_NPM_DIR}"
  VERBATIM)

# The page: index.html as is, app.js + app.css bundled and minified (uPlot inside). esbuild finds
# node_modules through NODE_PATH since they are not beside the sources.
set(web_out ${CMAKE_CURRENT_BINARY_DIR}/web)
file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css)
add_custom_command(OUTPUT ${web_out}/app.js ${web_out}/app.css ${web_out}/index.html
  COMMAND ${CMAKE_COMMAND} -E make_directory ${web_out}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${FAIS_VIEW_NPM_DIR}/node_modules
          ${FAIS_VIEW_NPM_DIR}/node_modules/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/web/app.js
          --bundle --minify --format=iife --target=es2020 --log-level=warning --outfile=${web_out}/app.js
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${web_out}/index.html
  DEPENDS ${npm_stamp} ${web_sources} ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html
  COMMENT "viewer: bundling the page into ${web_out}"
  VERBATIM)
add_custom_target(fais_view_page DEPENDS ${web_out}/app.js ${web_out}/app.css ${web_out}/index.html)

fais_add_process(NAME fais_view SOURCES src/view_main.cpp
  LIBS fais::view_core fais::view_live CLI11::CLI11 PkgConfig::HTTPLIB)
target_compile_definitions(fais_view PRIVATE FAIS_VIEW_WEB_DIR="${web_out}")
add_dependencies(fais_view fais_view_page)

if(BUILD_TESTING)
  # fais::view_core on a record made in the test (Catch2).
  fais_add_unit_test(NAME fais_view_unit_tests
    SOURCES ${PROJECT_SOURCE_DIR}/tests/viewer/test_replay.cpp ${PROJECT_SOURCE_DIR}/tests/viewer/test_live.cpp
    LIBS fais::view_core fais::view_live fais::kernel_record fais::gis_core)

  # Issue 15's acceptance: headless Chromium replays a sakae record at cycle 50.
  # Missing tools fail this test with a message, not the configure of everything else.
  find_program(FAIS_CHROMIUM NAMES chromium chromium-browser)
  find_program(FAIS_SQLITE3 sqlite3)
  add_test(NAME "viewer: headless chromium replays a sakae record at cycle 50"
    COMMAND ${FAIS_NODE} ${PROJECT_SOURCE_DIR}/tests/viewer/replay_sakae.mjs)
  set_tests_properties("viewer: headless chromium replays a sakae record at cycle 50" PROPERTIES
    LABELS e2e TIMEOUT 180
    ENVIRONMENT "FAIS_ROOT=${PROJECT_SOURCE_DIR};FAIS_BIN=${PROJECT_BINARY_DIR}/bin;FAIS_NODE_MODULES=${FAIS_VIEW_NPM_DIR}/node_modules;FAIS_CHROMIUM=${FAIS_CHROMIUM};FAIS_SQLITE3=${FAIS_SQLITE3};FAIS_ARTEFACTS=${PROJECT_BINARY_DIR}/test-artefacts")

  # Live mode: fais_view --live follows a realtime run of maps/test on a private domain, checked
  # against its record as it grows. RUN_SERIAL: a realtime run keeps its timing honest alone.
  add_test(NAME "viewer: live mode follows a running system over DDS in headless chromium"
    COMMAND ${FAIS_NODE} ${PROJECT_SOURCE_DIR}/tests/viewer/live_test.mjs)
  set_tests_properties("viewer: live mode follows a running system over DDS in headless chromium" PROPERTIES
    LABELS e2e TIMEOUT 180 RUN_SERIAL TRUE
    ENVIRONMENT "FAIS_ROOT=${PROJECT_SOURCE_DIR};FAIS_BIN=${PROJECT_BINARY_DIR}/bin;FAIS_NODE_MODULES=${FAIS_VIEW_NPM_DIR}/node_modules;FAIS_CHROMIUM=${FAIS_CHROMIUM};FAIS_SQLITE3=${FAIS_SQLITE3};FAIS_ARTEFACTS=${PROJECT_BINARY_DIR}/test-artefacts")
endif()
