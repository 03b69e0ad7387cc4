# SPDX-License-Identifier: Apache-2.0
# `cpack -G DEB --config build/CPackConfig.cmake` (README.md, "Installing the Debian packages"):
#   igmpc      the binaries, the shipped scenarios and QoS profiles, the documents. Its Depends
#              are the shared libraries the binaries link (dpkg-shlibdeps).
#   igmpc-dev  the static libraries, public headers and the CMake package. Depends on igmpc (the
#              same version) and the -dev packages find_package(igmpc) finds again.
# Both install under /usr.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME igmpc)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "igmpc developers")
set(CPACK_PACKAGE_CONTACT "igmpc developers <dev@igmpc.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL applications development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # NAME_VERSION_ARCH.deb

set(CPACK_DEBIAN_APPLICATIONS_PACKAGE_NAME igmpc)
set(CPACK_DEBIAN_APPLICATIONS_PACKAGE_SECTION science)
set(CPACK_DEBIAN_APPLICATIONS_PACKAGE_SHLIBDEPS ON)
# CPack takes CPACK_PACKAGE_DESCRIPTION_SUMMARY as each package's synopsis line and these as the
# extended description.
set(CPACK_COMPONENT_APPLICATIONS_DESCRIPTION
    "igmpc steers robots to gather information under uncertainty: EKF and EIF estimation, a \
receding-horizon planner with hard no-go-zone constraints and an optional Ipopt refinement. \
This package holds the igmpc command (run, experiment, report, bench), the fleet's processes \
over Fast DDS (igmpc-simulator, igmpc-agent, igmpc-coordinator), the shipped scenarios and the \
QoS profiles.")

set(dev_depends "igmpc (= ${PROJECT_VERSION})" libeigen3-dev)
if(TARGET igmpc_logging)
  list(APPEND dev_depends libspdlog-dev)
endif()
if(TARGET igmpc_scenario)
  list(APPEND dev_depends libprotobuf-dev)
endif()
if(TARGET igmpc_refine)
  list(APPEND dev_depends coinor-libipopt-dev pkg-config)
endif()
if(TARGET igmpc_dds)
  list(APPEND dev_depends libfastrtps-dev libfastcdr-dev nlohmann-json3-dev)
endif()
list(JOIN dev_depends ", " CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME igmpc-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "The static libraries of igmpc (igmpc::core, which needs Eigen alone, igmpc::report, \
igmpc::scenario, igmpc::refine, igmpc::runtime, igmpc::dds and igmpc::nodes), their public \
headers and the CMake package: find_package(igmpc 0.2 REQUIRED COMPONENTS core).")

include(CPack)
