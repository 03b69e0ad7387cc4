# SPDX-License-Identifier: Apache-2.0
# What a build says about itself:
#   igmpc/version.h        the version macros (configure time), for projects that use an
#                          installed igmpc (installed with the core; not used inside the build).
#   igmpc_build_info       buildInfo() and versionLine() for `--version`: the version, the git
#                          commit, whether the tree was dirty, the build type. Regenerated at
#                          every build; linked by the binaries only.
set(IGMPC_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${IGMPC_GENERATED_INCLUDE_DIR}/igmpc/version.h @ONLY)

set(IGMPC_BUILD_INFO_SOURCE ${PROJECT_BINARY_DIR}/generated/build_info.cc)
add_custom_target(igmpc_build_info_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${IGMPC_BUILD_INFO_SOURCE}
          -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/build_info.cc.in -DVERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/igmpc_build_info.cmake
  BYPRODUCTS ${IGMPC_BUILD_INFO_SOURCE}
  COMMENT "Build info: version, git commit and tree state"
  VERBATIM)
add_library(igmpc_build_info STATIC
            ${PROJECT_SOURCE_DIR}/common/build_info/igmpc/build_info/version_line.cc
            ${PROJECT_SOURCE_DIR}/common/build_info/igmpc/build_info/record_provenance.cc
            ${IGMPC_BUILD_INFO_SOURCE})
add_dependencies(igmpc_build_info igmpc_build_info_source)
target_include_directories(igmpc_build_info PUBLIC ${PROJECT_SOURCE_DIR}/common/build_info)
target_link_libraries(igmpc_build_info PUBLIC igmpc_core PRIVATE igmpc_warnings)
