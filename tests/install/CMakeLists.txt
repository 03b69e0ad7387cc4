# SPDX-License-Identifier: Apache-2.0
# What another project sees of igmpc: the install tree and its CMake package, the examples built
# against it, the parts a configure turns off, the Debian packages, --version, and the shipped
# files found from any folder (README.md, "Installing igmpc and using it from another project"). Label "install".
# Also the exit codes (label "cli") and the API reference of the public headers (label "docs").
set(work ${CMAKE_CURRENT_BINARY_DIR})

# The consumers link igmpc's libraries as they are built; under the sanitizers those need the
# sanitizer runtime, which a consumer does not link: the Release build (build/) runs them.
if(NOT IGMPC_SANITIZE)
  add_test(NAME Install.ExamplesBuildAndRunAgainstTheInstalledPackage
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${work}/install)
  set_tests_properties(Install.ExamplesBuildAndRunAgainstTheInstalledPackage PROPERTIES
                       TIMEOUT 900)
endif()

add_test(NAME Install.EigenAloneConfiguresTheCoreAndNamesEachMissingPart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parts_test.sh ${PROJECT_SOURCE_DIR} ${work}/parts)
set_tests_properties(Install.EigenAloneConfiguresTheCoreAndNamesEachMissingPart PROPERTIES
                     TIMEOUT 300)

find_program(DPKG_DEB dpkg-deb)
if(DPKG_DEB AND NOT IGMPC_SANITIZE)
  add_test(NAME Package.DebianPackagesHoldTheirFilesAndDependencies
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${work}/deb)
  set_tests_properties(Package.DebianPackagesHoldTheirFilesAndDependencies PROPERTIES
                       TIMEOUT 300)
endif()

add_test(NAME ShippedFiles.CommandsFindTheScenariosFromAnyFolder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_files_test.sh $<TARGET_FILE:igmpc>
                 ${PROJECT_SOURCE_DIR} ${work}/shipped)
set_tests_properties(ShippedFiles.CommandsFindTheScenariosFromAnyFolder PROPERTIES TIMEOUT 300)

add_test(NAME Version.EveryBinaryAndScriptPrintsVersionCommitTreeAndBuildType
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/version_test.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_VERSION} "${CMAKE_BUILD_TYPE}" $<TARGET_FILE:igmpc>
                 $<TARGET_FILE:igmpc-simulator> $<TARGET_FILE:igmpc-agent>
                 $<TARGET_FILE:igmpc-coordinator> $<TARGET_FILE:igmpc-viewer>)
set_tests_properties(Version.EveryBinaryAndScriptPrintsVersionCommitTreeAndBuildType PROPERTIES
                     TIMEOUT 60)

get_property(install_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${install_tests} PROPERTIES LABELS install)
# `cmake --install` and cpack both install this build tree (and write its install manifest):
# one at a time.
foreach(test Install.ExamplesBuildAndRunAgainstTheInstalledPackage
             Package.DebianPackagesHoldTheirFilesAndDependencies)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES RESOURCE_LOCK igmpc_install_of_the_build_tree)
  endif()
endforeach()

# The exit-code convention of every binary (README.md, "Exit codes").
add_test(NAME ExitCodes.UsageErrorsExitTwoAndInterruptsExit130
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${work}/exit_codes)
set_tests_properties(ExitCodes.UsageErrorsExitTwoAndInterruptsExit130 PROPERTIES
                     LABELS cli TIMEOUT 120)

# The API reference of the public headers (docs/Doxyfile) builds with no doxygen warning.
add_test(NAME ApiDocs.PublicHeadersAreDocumentedWithoutDoxygenWarnings
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/api_docs_test.sh ${PROJECT_SOURCE_DIR}
                 ${work}/api_docs)
set_tests_properties(ApiDocs.PublicHeadersAreDocumentedWithoutDoxygenWarnings PROPERTIES
                     LABELS docs TIMEOUT 120)

# Every source file names its licence in its first comment (deploy/spdx-headers.sh).
add_test(NAME Licence.EverySourceFileNamesItsLicence
  COMMAND ${PROJECT_SOURCE_DIR}/deploy/spdx-headers.sh --check)
set_tests_properties(Licence.EverySourceFileNamesItsLicence PROPERTIES LABELS docs TIMEOUT 120)

# The layers of docs/architecture.md, on every #include of common/
add_test(NAME Layering.EveryIncludeKeepsToItsLayer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Layering.EveryIncludeKeepsToItsLayer PROPERTIES LABELS docs TIMEOUT 60)

# The CMake targets enforce the layers: each exports only its own include folder.
set(eigen_includes $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
set(core_includes $<TARGET_PROPERTY:igmpc_core,INTERFACE_INCLUDE_DIRECTORIES>)
add_test(NAME Layering.TheCoreTargetCannotSeeTheOtherLayers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/include_folders_test.sh ${CMAKE_CXX_COMPILER}
          ${work}/include_folders core "${core_includes};${eigen_includes}"
          visible:igmpc/planning/geolocation_planner.h visible:igmpc/mission/geolocation_mission.h
          hidden:igmpc/runtime/transport.h hidden:igmpc/dds/fastdds_transport.h
          hidden:igmpc/scenario/scenario.h hidden:igmpc/report/svg_writer.h
          hidden:igmpc/refine/ipopt_geolocation_refiner.h hidden:igmpc/logging.h)
set_tests_properties(Layering.TheCoreTargetCannotSeeTheOtherLayers PROPERTIES
                     LABELS docs TIMEOUT 120)
if(TARGET igmpc_runtime)
  set(runtime_includes $<TARGET_PROPERTY:igmpc_runtime,INTERFACE_INCLUDE_DIRECTORIES>)
  add_test(NAME Layering.TheRuntimeTargetCannotSeeTheFastDdsAdapter
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/include_folders_test.sh ${CMAKE_CXX_COMPILER}
            ${work}/include_folders runtime
            "${runtime_includes};${core_includes};${eigen_includes}"
            visible:igmpc/runtime/node_endpoint.h visible:igmpc/runtime/in_process_transport.h
            hidden:igmpc/dds/fastdds_transport.h hidden:igmpc/dds/msg_conversions.h
            hidden:igmpc/scenario/scenario.h)
  set_tests_properties(Layering.TheRuntimeTargetCannotSeeTheFastDdsAdapter PROPERTIES
                       LABELS docs TIMEOUT 120)
endif()
if(TARGET igmpc_viewer)
  # The viewer reads samples through the Transport only: no Fast DDS, no scenario files.
  set(viewer_includes $<TARGET_PROPERTY:igmpc_viewer,INTERFACE_INCLUDE_DIRECTORIES>)
  add_test(NAME Layering.TheViewerTargetCannotSeeTheFastDdsAdapter
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/include_folders_test.sh ${CMAKE_CXX_COMPILER}
            ${work}/include_folders viewer
            "${viewer_includes};${runtime_includes};${core_includes};${eigen_includes}"
            visible:igmpc/viewer/mission_view.h visible:igmpc/viewer/viewer_subscription.h
            hidden:igmpc/dds/fastdds_transport.h hidden:igmpc/scenario/scenario.h
            hidden:services/viewer/viewer_server.h)
  set_tests_properties(Layering.TheViewerTargetCannotSeeTheFastDdsAdapter PROPERTIES
                       LABELS docs TIMEOUT 120)
endif()
