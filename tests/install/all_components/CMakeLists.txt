# SPDX-License-Identifier: Apache-2.0
# A consumer of every component of an installed igmpc (tests/install/install_test.sh): each target
# must exist, and one executable links the refiner (Ipopt) and the Fast DDS transport, so every
# dependency the package finds again must also link.
cmake_minimum_required(VERSION 3.25)
project(igmpc_all_components LANGUAGES CXX)

find_package(igmpc 0.2 REQUIRED COMPONENTS core report logging scenario refine runtime dds nodes)
foreach(target core report logging scenario refine runtime dds nodes agent_node simulator_node
               coordinator_node)
  if(NOT TARGET igmpc::${target})
    message(FATAL_ERROR "find_package(igmpc) gave no target igmpc::${target}")
  endif()
endforeach()
if(NOT EXISTS ${igmpc_DATA_DIR}/scenarios/geolocation_paper.textproto OR
   NOT EXISTS ${igmpc_DATA_DIR}/fastdds_profiles.xml)
  message(FATAL_ERROR "igmpc_DATA_DIR ${igmpc_DATA_DIR} lacks the shipped scenarios or profiles")
endif()
message(STATUS "igmpc ${igmpc_VERSION} from ${igmpc_DIR}, data in ${igmpc_DATA_DIR}")

add_executable(all_components main.cc)
target_compile_features(all_components PRIVATE cxx_std_20)
target_link_libraries(all_components PRIVATE igmpc::nodes igmpc::refine igmpc::scenario
                      igmpc::report igmpc::logging)
