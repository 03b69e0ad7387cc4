# SPDX-License-Identifier: Apache-2.0
# igmpc::viewer: the mission as a read-only observer sees it (docs/viewer.md): the view kept from
# runtime samples or replayed from run.json, its JSON messages and the Foxglove WebSocket
# protocol's messages and channels. No Fast DDS and no network code: igmpc-viewer
# (services/viewer) serves them.
find_package(nlohmann_json 3 REQUIRED)
add_library(igmpc_viewer
  igmpc/viewer/confidence_ellipse.cc
  igmpc/viewer/foxglove_channels.cc
  igmpc/viewer/foxglove_protocol.cc
  igmpc/viewer/foxglove_scene.cc
  igmpc/viewer/live_view_feed.cc
  igmpc/viewer/viewer_announcement.cc
  igmpc/viewer/mission_view.cc
  igmpc/viewer/run_replay.cc
  igmpc/viewer/view_json.cc
  igmpc/viewer/viewer_subscription.cc
)
add_library(igmpc::viewer ALIAS igmpc_viewer)
target_include_directories(igmpc_viewer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_viewer
  PUBLIC igmpc::core igmpc::runtime nlohmann_json::nlohmann_json
  PRIVATE igmpc::logging $<BUILD_INTERFACE:igmpc_warnings>)
