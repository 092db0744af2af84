# fais::msgs: the wire types, generated from the IDL at build time by ONE fastddsgen call (each
# call costs ~2.5 s of JVM start-up, G5) into the build tree. Nothing generated is committed
# (STYLE 5.4, appendix A). Output goes to <gen>/fais/msg so code includes "fais/msg/gis.h".
#
# No -typeobject: fastddsgen 2.3.0's TypeObject code re-registers every type in every message's
# constructor (each sequence element too) with no run-once guard; perf showed it above all else,
# and dropping it took 10 scripted agents on sakae from 12.6 to 106.6 lockstep cycles/s
# (fais_bench kernel). It also keeps writers from announcing TypeInformation, which Cyclone
# rejects (G13). A DDS spy that needs TypeObjects (issue 5) must build them once, on its own.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_dir ${gen_root}/fais/msg)
set(idl_names common gis kernel agent fire)
set(idl_files "")
set(gen_files "")
foreach(n ${idl_names})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${n}.idl)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    list(APPEND gen_files ${gen_dir}/${n}${suffix})
  endforeach()
endforeach()

add_custom_command(OUTPUT ${gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${gen_dir} -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: ${idl_names}"
  VERBATIM)

# No fais_warnings: the code is generated, and not ours to fix.
add_library(fais_msgs STATIC ${gen_files})
target_include_directories(fais_msgs SYSTEM PUBLIC ${gen_root})
target_link_libraries(fais_msgs PUBLIC fastrtps fastcdr)
set_target_properties(fais_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(fais::msgs ALIAS fais_msgs)
