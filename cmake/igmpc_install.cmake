# SPDX-License-Identifier: Apache-2.0
# `cmake --install build --prefix P`: the libraries, public headers, binaries, shipped data and a
# CMake package, so that another project can write
#   find_package(igmpc 0.2 REQUIRED COMPONENTS core)
#   target_link_libraries(app PRIVATE igmpc::core)
# Each component is an export set of its own with its own dependencies (cmake/igmpcConfig.cmake.in
# finds them again with find_dependency), so a project that asks for the core needs Eigen alone.
#
#   component  targets                                      needs
#   core       igmpc::core                                  Eigen3
#   report     igmpc::report                                core
#   logging    igmpc::logging                               spdlog
#   scenario   igmpc::scenario                              core, report, Protobuf
#   refine     igmpc::refine                                core, logging, Ipopt (pkg-config)
#   runtime    igmpc::runtime (middleware-free runtime)     core, logging, report, Threads,
#                                                           nlohmann_json
#   dds        igmpc::dds (the Fast DDS adapter)            runtime, core, logging, report, Fast DDS
#   nodes      igmpc::nodes = igmpc::agent_node,            dds, runtime, core, report
#              igmpc::simulator_node, igmpc::coordinator_node
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(IGMPC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/igmpc)
set(IGMPC_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/igmpc)
set(IGMPC_INSTALL_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/igmpc)
set(IGMPC_SOURCE_HEADERS ${PROJECT_SOURCE_DIR}/common)
set(IGMPC_EXPORTED_COMPONENTS "")

# igmpc_install_component(NAME TARGETS target... [HEADERS_FROM dir DESTINATION subdir
#                         [EXCLUDE pattern...]]): installs the targets into export set
# igmpc-NAME and the headers (*.h) of dir into include/subdir.
function(igmpc_install_component name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "TARGETS")
  install(TARGETS ${arg_TARGETS} EXPORT igmpc-${name}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT igmpc-${name} NAMESPACE igmpc:: FILE igmpc-${name}-targets.cmake
          DESTINATION ${IGMPC_INSTALL_CMAKEDIR} COMPONENT development)
  set(IGMPC_EXPORTED_COMPONENTS ${IGMPC_EXPORTED_COMPONENTS} ${name} PARENT_SCOPE)
endfunction()

# igmpc_install_headers(FROM DESTINATION [EXCLUDE file...]): FROM/*.h into include/DESTINATION.
function(igmpc_install_headers from destination)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "EXCLUDE")
  file(GLOB headers ${from}/*.h)
  foreach(excluded IN LISTS arg_EXCLUDE)
    list(REMOVE_ITEM headers ${from}/${excluded})
  endforeach()
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${destination}
          COMPONENT development)
endfunction()

# --- core and report (always) -----------------------------------------------------------------
set_target_properties(igmpc_core PROPERTIES EXPORT_NAME core)
igmpc_install_component(core TARGETS igmpc_core)
foreach(folder constraints core estimation mission models objectives planning sensors simulation)
  igmpc_install_headers(${IGMPC_SOURCE_HEADERS}/core/igmpc/${folder} igmpc/${folder})
endforeach()
install(FILES ${IGMPC_GENERATED_INCLUDE_DIR}/igmpc/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/igmpc COMPONENT development)

set_target_properties(igmpc_report PROPERTIES EXPORT_NAME report)
igmpc_install_component(report TARGETS igmpc_report)
igmpc_install_headers(${IGMPC_SOURCE_HEADERS}/report/igmpc/report igmpc/report)

if(TARGET igmpc_logging)
  set_target_properties(igmpc_logging PROPERTIES EXPORT_NAME logging)
  target_include_directories(igmpc_logging
                             PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  igmpc_install_component(logging TARGETS igmpc_logging)
  igmpc_install_headers(${PROJECT_SOURCE_DIR}/common/logging/igmpc igmpc)
endif()

if(TARGET igmpc_scenario)
  set_target_properties(igmpc_scenario PROPERTIES EXPORT_NAME scenario)
  igmpc_install_component(scenario TARGETS igmpc_scenario)
  igmpc_install_headers(${IGMPC_SOURCE_HEADERS}/scenario/igmpc/scenario igmpc/scenario)
endif()

if(TARGET igmpc_refine)
  set_target_properties(igmpc_refine PROPERTIES EXPORT_NAME refine)
  igmpc_install_component(refine TARGETS igmpc_refine)
  # The Ipopt adapter's header stays inside the library.
  igmpc_install_headers(${IGMPC_SOURCE_HEADERS}/refine/igmpc/refine igmpc/refine
                        EXCLUDE refinement_tnlp_internal.h)
endif()

if(TARGET igmpc_dds)
  set_target_properties(igmpc_runtime PROPERTIES EXPORT_NAME runtime)
  igmpc_install_component(runtime TARGETS igmpc_runtime)
  igmpc_install_headers(${IGMPC_SOURCE_HEADERS}/runtime/igmpc/runtime igmpc/runtime)

  # The generated wire types are linked, not installed: no installed header includes them.
  set_target_properties(igmpc_dds PROPERTIES EXPORT_NAME dds)
  set_target_properties(igmpc_dds_types PROPERTIES EXPORT_NAME dds_types)
  igmpc_install_component(dds TARGETS igmpc_dds igmpc_dds_types)
  # The headers that include Fast DDS or the generated types are the adapter's own.
  igmpc_install_headers(${IGMPC_SOURCE_HEADERS}/dds/igmpc/dds igmpc/dds
                        EXCLUDE datagram_fault_transport.h fastdds_factory.h msg_conversions.h
                                wire_types.h fault_injector.h robot_content_filter.h)

  add_library(igmpc_nodes INTERFACE)
  add_library(igmpc::nodes ALIAS igmpc_nodes)
  target_link_libraries(igmpc_nodes INTERFACE
                        igmpc_agent_node igmpc_simulator_node igmpc_coordinator_node)
  set(nodes_include ${CMAKE_INSTALL_INCLUDEDIR}/igmpc/nodes)
  foreach(node agent simulator coordinator)
    set_target_properties(igmpc_${node}_node PROPERTIES EXPORT_NAME ${node}_node)
    target_include_directories(igmpc_${node}_node PUBLIC $<INSTALL_INTERFACE:${nodes_include}>)
    add_library(igmpc::${node}_node ALIAS igmpc_${node}_node)
  endforeach()
  set_target_properties(igmpc_nodes PROPERTIES EXPORT_NAME nodes)
  igmpc_install_component(nodes TARGETS igmpc_nodes igmpc_agent_node igmpc_simulator_node
                                        igmpc_coordinator_node)
  # Included as "agents/...", "simulator/...", "services/coordinator/..." as in the source tree.
  igmpc_install_headers(${PROJECT_SOURCE_DIR}/agents igmpc/nodes/agents)
  igmpc_install_headers(${PROJECT_SOURCE_DIR}/simulator igmpc/nodes/simulator)
  igmpc_install_headers(${PROJECT_SOURCE_DIR}/services/coordinator
                        igmpc/nodes/services/coordinator)
endif()

# --- binaries, shipped data, documents -----------------------------------------------------------
foreach(binary igmpc igmpc-simulator igmpc-agent igmpc-coordinator igmpc-viewer)
  if(TARGET ${binary})
    install(TARGETS ${binary} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT applications)
  endif()
endforeach()
# Found by the binaries from any working directory (igmpc/scenario/shipped_files.h).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${IGMPC_INSTALL_DATADIR}/scenarios
        COMPONENT applications FILES_MATCHING PATTERN "*.textproto")
install(FILES ${PROJECT_SOURCE_DIR}/deploy/fastdds_profiles.xml
        DESTINATION ${IGMPC_INSTALL_DATADIR} COMPONENT applications)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
              ${PROJECT_SOURCE_DIR}/CHANGELOG.md ${PROJECT_SOURCE_DIR}/CITATION.cff
        DESTINATION ${IGMPC_INSTALL_DOCDIR} COMPONENT applications)

# --- the CMake package ---------------------------------------------------------------------------
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/igmpcConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/igmpcConfig.cmake
                              INSTALL_DESTINATION ${IGMPC_INSTALL_CMAKEDIR}
                              PATH_VARS IGMPC_INSTALL_DATADIR)
# Before 1.0 a minor version may change the API: 0.2.x satisfies a request for 0.2 only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/igmpcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/igmpcConfig.cmake ${PROJECT_BINARY_DIR}/igmpcConfigVersion.cmake
        DESTINATION ${IGMPC_INSTALL_CMAKEDIR} COMPONENT development)
