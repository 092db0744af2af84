# fais::msgs: the wire types, generated from the IDL at build time by ONE fastddsgen call (each
# call costs ~2.5 s of JVM start-up, G5) into the build tree. Nothing generated is committed
# (STYLE 5.4, appendix A). Output goes to <gen>/fais/msg so code includes "fais/msg/gis.h".
#
# -typeobject also emits <name>TypeObject.{h,cxx}, so a future spy can build DynamicTypes from our
# own TypeObjects (toolchain.md 9c). Constructing any generated type registers its TypeObjects;
# fais::transport therefore turns off auto_fill_type_information/type_object on every registered
# type so writers do not announce TypeInformation, which Cyclone rejects (G13).
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_dir ${gen_root}/fais/msg)
set(idl_names common gis kernel agent fire)
set(idl_files "")
set(gen_files "")
foreach(n ${idl_names})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${n}.idl)
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx TypeObject.h TypeObject.cxx)
    list(APPEND gen_files ${gen_dir}/${n}${suffix})
  endforeach()
endforeach()

add_custom_command(OUTPUT ${gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -replace -typeobject -cs -d ${gen_dir} -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_files}
  DEPENDS ${idl_files}
  COMMENT "fastddsgen: ${idl_names}"
  VERBATIM)

# No fais_warnings: the code is generated, and not ours to fix.
add_library(fais_msgs STATIC ${gen_files})
target_include_directories(fais_msgs SYSTEM PUBLIC ${gen_root})
target_link_libraries(fais_msgs PUBLIC fastrtps fastcdr)
set_target_properties(fais_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(fais::msgs ALIAS fais_msgs)
