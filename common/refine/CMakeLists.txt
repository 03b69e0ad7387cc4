# SPDX-License-Identifier: Apache-2.0
# igmpc::refine: the Ipopt refiner behind the core's GeolocationRefiner interface. Ipopt headers
# stay in ipopt_geolocation_refiner.cc; the NLP formulation is solver independent.
add_library(igmpc_refine
  igmpc/refine/geolocation_refinement_nlp.cc
  igmpc/refine/ipopt_geolocation_refiner.cc
  igmpc/refine/observation_reach.cc
)
add_library(igmpc::refine ALIAS igmpc_refine)
target_include_directories(igmpc_refine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_refine
  PUBLIC igmpc::core
  PRIVATE PkgConfig::IPOPT igmpc::logging $<BUILD_INTERFACE:igmpc_warnings>)
