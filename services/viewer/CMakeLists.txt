# SPDX-License-Identifier: Apache-2.0
# igmpc-viewer: joins a mission's DDS domain read-only and serves its live view (a web page and
# the Foxglove WebSocket protocol, Boost.Beast), or replays a run.json (docs/viewer.md).
# Read at configure time, so an edit of either file must configure again.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html IGMPC_VIEWER_INDEX_HTML)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js IGMPC_VIEWER_JS)
configure_file(viewer_pages.cc.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_pages.cc @ONLY)

add_library(igmpc_viewer_node STATIC
  live_viewer.cc
  replay_viewer.cc
  view_publisher.cc
  viewer_server.cc
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_pages.cc
)
target_include_directories(igmpc_viewer_node PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(igmpc_viewer_node
  PUBLIC igmpc::viewer igmpc::runtime igmpc::core
  PRIVATE Boost::headers igmpc::logging Threads::Threads $<BUILD_INTERFACE:igmpc_warnings>)

add_executable(igmpc-viewer main.cc)
target_link_libraries(igmpc-viewer PRIVATE igmpc_viewer_node igmpc::runtime_cli igmpc::dds
                      igmpc::scenario igmpc::logging igmpc_warnings)
