# SPDX-License-Identifier: Apache-2.0
# igmpc::dds: the Fast DDS adapter. The ONLY target (with the generated code and the fault
# injector) that includes Fast DDS headers: wire types generated from idl/igmpc.idl, toMsg/fromMsg
# conversions, the Fast DDS implementation of igmpc::runtime's Transport, its factory (profiles,
# security, datagram faults) and the default QoS profiles.
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(IGMPC_IDL ${PROJECT_SOURCE_DIR}/idl/igmpc.idl)
set(IGMPC_DDS_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(IGMPC_DDS_GENERATED
  ${IGMPC_DDS_GENERATED_DIR}/igmpc.h
  ${IGMPC_DDS_GENERATED_DIR}/igmpc.cxx
  ${IGMPC_DDS_GENERATED_DIR}/igmpcPubSubTypes.h
  ${IGMPC_DDS_GENERATED_DIR}/igmpcPubSubTypes.cxx)
# -replace: without it fastddsgen silently keeps stale files and exits 0.
add_custom_command(
  OUTPUT ${IGMPC_DDS_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${IGMPC_DDS_GENERATED_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${IGMPC_DDS_GENERATED_DIR} ${IGMPC_IDL} > fastddsgen.log
  DEPENDS ${IGMPC_IDL}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "fastddsgen idl/igmpc.idl"
  VERBATIM)

# Generated code is not ours to fix: compiled without igmpc_warnings (so without -Werror).
add_library(igmpc_dds_types STATIC
  ${IGMPC_DDS_GENERATED_DIR}/igmpc.cxx
  ${IGMPC_DDS_GENERATED_DIR}/igmpcPubSubTypes.cxx)
set_target_properties(igmpc_dds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(igmpc_dds_types PUBLIC $<BUILD_INTERFACE:${IGMPC_DDS_GENERATED_DIR}>)
target_link_libraries(igmpc_dds_types PUBLIC fastrtps fastcdr)

# The QoS profiles built into every binary (used when no file is named).
file(READ ${PROJECT_SOURCE_DIR}/deploy/fastdds_profiles.xml IGMPC_DDS_PROFILES_XML)
configure_file(igmpc/dds/default_profiles.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_profiles.cc
               @ONLY)

add_library(igmpc_dds
  igmpc/dds/datagram_fault_transport.cc
  igmpc/dds/fastdds_factory.cc
  igmpc/dds/fastdds_options.cc
  igmpc/dds/fastdds_transport.cc
  igmpc/dds/msg_conversions.cc
  igmpc/dds/robot_content_filter.cc
  ${CMAKE_CURRENT_BINARY_DIR}/default_profiles.cc
)
add_library(igmpc::dds ALIAS igmpc_dds)
# Compiled on its own in unity builds (deploy/test.sh): its listener classes live in an anonymous
# namespace and are members of FastDdsTransport::Impl, which GCC reports (-Wsubobject-linkage)
# once the file is included into a unity source.
set_source_files_properties(igmpc/dds/fastdds_transport.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(igmpc_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# Fast DDS and the generated types stay PRIVATE: no other target can include them.
target_link_libraries(igmpc_dds
  PUBLIC igmpc::runtime igmpc::core igmpc::logging
  PRIVATE igmpc_dds_types igmpc::report $<BUILD_INTERFACE:igmpc_warnings>)

# Fault injection for the fault tests (docs/reliability.md): a participant that writes
# malformed or foreign samples on the real topics. Its own target, out of the adapter: only the
# test tool igmpc-fault-injector and the adapter's tests link it.
add_library(igmpc_fault_injection STATIC igmpc/dds/fault_injector.cc)
target_link_libraries(igmpc_fault_injection
  PUBLIC igmpc::dds
  PRIVATE igmpc_dds_types igmpc::report $<BUILD_INTERFACE:igmpc_warnings>)
