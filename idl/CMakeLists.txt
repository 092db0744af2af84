# fais::msgs: the wire types, generated from the IDL at build time by ONE fastddsgen call (each
# call costs ~2.5 s of JVM start-up, G5) into the build tree. Nothing generated is committed
# (STYLE 5.4, appendix A). Output goes to <gen>/fais/msg so code includes "fais/msg/gis.h".
#
# No -typeobject: fastddsgen 2.3.0's TypeObject code re-registers every type in every message's
# constructor (each sequence element too) with no run-once guard; perf showed it above all else,
# and dropping it took 10 scripted agents on sakae from 12.6 to 106.6 lockstep cycles/s
# (fais_bench kernel). It also keeps writers from announcing TypeInformation, which Cyclone
# rejects (G13). A DDS spy that needs TypeObjects (issue 5) must build them once, on its own.
fais_generate_idl(OUT ${CMAKE_CURRENT_BINARY_DIR}/generated LIBRARY fais_msgs COMMENT "fastddsgen: the wire types")
add_library(fais::msgs ALIAS fais_msgs)
