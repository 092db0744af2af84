# fais::transport_qos: how every participant the project creates is configured (the explicit XML
# profiles of launch/qos plus the process's transport options). No wire types, so DDS tools that
# bring their own type support (the spy) link it without the generated code.
fais_add_library(NAME fais_transport_qos ALIAS fais::transport_qos
  SOURCES src/participant_qos.cpp
  PUBLIC_LIBS fais::core fastrtps)
target_compile_definitions(fais_transport_qos PRIVATE FAIS_QOS_DIR="${PROJECT_SOURCE_DIR}/launch/qos")

# fais::transport: the one place that binds topic names to wire types and QoS (topics.hpp),
# participants, typed writers and readers, and the codec between the world model (fais::core)
# and its wire types.
fais_add_library(NAME fais_transport ALIAS fais::transport
  SOURCES src/topics.cpp src/participant.cpp src/endpoint.cpp src/world_codec.cpp
  PUBLIC_LIBS fais::core fais::msgs fais::transport_qos)
