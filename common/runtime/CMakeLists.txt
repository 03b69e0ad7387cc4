# SPDX-License-Identifier: Apache-2.0
# igmpc::runtime: the middleware-free runtime the fleet's processes are written on (docs/
# architecture.md): the samples and topics, the Transport interface and its in-process
# implementation, inbox and endpoint, sample validation, the exactly-once contribution ledger,
# peers and heartbeats, start-up rejoin, stop signals, step modes, step journals, the node
# report and the node skeleton (node_lifecycle.h: wiring, heartbeat, waits, start-up handshake,
# end). No Fast DDS header: the adapter (igmpc::dds) implements Transport on top of it.
find_package(nlohmann_json 3 REQUIRED)
add_library(igmpc_runtime
  igmpc/runtime/contribution_ledger.cc
  igmpc/runtime/coordinator_choice.cc
  igmpc/runtime/drop_counters.cc
  igmpc/runtime/heartbeat_sender.cc
  igmpc/runtime/in_process_transport.cc
  igmpc/runtime/inbox.cc
  igmpc/runtime/mission_identity.cc
  igmpc/runtime/mission_ids.cc
  igmpc/runtime/node_endpoint.cc
  igmpc/runtime/node_lifecycle.cc
  igmpc/runtime/node_report.cc
  igmpc/runtime/resource_usage.cc
  igmpc/runtime/peer_table.cc
  igmpc/runtime/process_stall.cc
  igmpc/runtime/publisher_partition.cc
  igmpc/runtime/sample_validator.cc
  igmpc/runtime/sample_filter.cc
  igmpc/runtime/samples.cc
  igmpc/runtime/startup_rejoin.cc
  igmpc/runtime/step_journal.cc
  igmpc/runtime/step_mode.cc
  igmpc/runtime/step_ticker.cc
  igmpc/runtime/stop_signal.cc
)
add_library(igmpc::runtime ALIAS igmpc_runtime)
target_include_directories(igmpc_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_runtime
  PUBLIC igmpc::core Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE igmpc::report igmpc::logging $<BUILD_INTERFACE:igmpc_warnings>)
