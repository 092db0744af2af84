# fais::transport: the one place that binds topic names to wire types and QoS (topics.hpp),
# participants from the explicit XML profiles of launch/qos, typed writers and readers, and the
# codec between the world model (fais::core) and its wire types.
fais_add_library(NAME fais_transport ALIAS fais::transport
  SOURCES src/topics.cpp src/participant.cpp src/endpoint.cpp src/world_codec.cpp
  PUBLIC_LIBS fais::core fais::msgs)
target_compile_definitions(fais_transport PRIVATE FAIS_QOS_DIR="${PROJECT_SOURCE_DIR}/launch/qos")
