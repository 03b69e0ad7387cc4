# SPDX-License-Identifier: Apache-2.0
# The distributed runtime's tests.
#   igmpc_runtime_tests: the adapter and the runtimes in one process (in-process transport, Fast
#                        DDS loopback, datagram faults between two participants). Fast.
#   igmpc_system_tests:  real processes over real Fast DDS (launch-local.sh, network namespaces,
#                        fault injection, docker-compose config). Label "system".
#   igmpc_fault_tests:   processes killed, hung and restarted, packet loss in network
#                        namespaces, datagrams delayed, duplicated and reordered
#                        (docs/reliability.md), a fleet on routed networks without multicast
#                        meeting through two discovery servers (docs/runtime.md). Label "fault".
#   igmpc_security_tests: the same with DDS-Security on (docs/security.md). Label "security".
find_package(nlohmann_json 3 REQUIRED)

# The DDS domain of a test process (test_domain.h).
add_library(igmpc_test_domain STATIC test_domain.cc)
target_link_libraries(igmpc_test_domain PRIVATE igmpc_warnings)

add_executable(igmpc_runtime_tests
  adapter_test.cc
  datagram_fault_transport_test.cc
  in_process_runtime_test.cc
  node_lifecycle_test.cc
  standby_coordinator_test.cc
  step_journal_test.cc
)
target_compile_definitions(igmpc_runtime_tests PRIVATE IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(igmpc_runtime_tests PRIVATE
  igmpc_simulator_node igmpc_agent_node igmpc_coordinator_node igmpc::dds igmpc_fault_injection
  igmpc::scenario
  igmpc_test_domain GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_runtime_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS runtime TIMEOUT 300)

# Test tool: publishes malformed contributions on the real topic (links only the adapter).
add_executable(igmpc-fault-injector fault_injector_main.cc)
target_link_libraries(igmpc-fault-injector PRIVATE igmpc_fault_injection igmpc::scenario CLI11::CLI11
                      igmpc_warnings)

# One test executable per process-level area. Its tests start 4 to 10 real processes each, and
# the binaries are built with it. ctest runs them side by side with other tests: each test process
# holds a DDS domain no other test uses (test_domain.h), its own run folders and its own network
# namespaces. The tests listed in SERIAL run alone (RUN_SERIAL): they count the Fast DDS
# shared-memory files of the whole machine, or assert deadlines that a loaded machine misses.
# A test that hangs is stopped after 240 s, 900 s under the sanitizers: there the fault tests run
# several times slower (the 100-step past-lease mission about 300 s).
function(igmpc_process_tests name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;SERIAL;PROPERTIES")
  list(JOIN arg_SERIAL ":" serial)
  add_executable(${name} ${arg_SOURCES} system_test_support.cc)
  target_compile_definitions(${name} PRIVATE
    IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IGMPC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    IGMPC_TEST_RUNS_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
  target_link_libraries(${name} PRIVATE
    igmpc_test_domain igmpc::scenario nlohmann_json::nlohmann_json GTest::gtest_main
    igmpc_warnings)
  add_dependencies(${name}
    igmpc-simulator igmpc-agent igmpc-coordinator igmpc-fault-injector igmpc)
  if(IGMPC_SANITIZE)
    set(properties LABELS ${label} TIMEOUT 900 ${arg_PROPERTIES})
  else()
    set(properties LABELS ${label} TIMEOUT 240 ${arg_PROPERTIES})
  endif()
  if(arg_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${serial}"
      PROPERTIES ${properties})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${serial}"
      PROPERTIES ${properties} RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  endif()
endfunction()

igmpc_process_tests(igmpc_system_tests system SOURCES system_test.cc
  SERIAL LaunchLocal.InterruptLeavesNoProcessAndNoSharedMemoryFile)
igmpc_process_tests(igmpc_fault_tests fault
  SOURCES fault_test.cc datagram_fault_test.cc routed_fleet_test.cc
  SERIAL Faults.AgentKilledAndRestartedCatchesUpAndNothingIsFusedTwice
         Faults.HungAgentIsNoticedAndRejoinsWithWhatItSaw
         Faults.AgentHungPastTheDdsLeaseIsDiscoveredAgainAndRejoins
         Faults.RestartedCoordinatorRebuildsTheBeliefAndResumesPlanning
         Faults.StoppedSimulatorIsWaitedOutAndTheRunIsTheFaultFreeOne
         Faults.PartitionedAgentFliesItsFallbackAndItsContributionsAreFusedAfterHealing
         Faults.AgentRestartSoakLeavesSharedMemoryAndMemoryFlat)
igmpc_process_tests(igmpc_security_tests security SOURCES security_test.cc)

# igmpc-viewer attached to real missions: the npm Foxglove client (tests/viewer) receives every
# step of a lockstep run, which equals the run without a viewer, and of a replay; headless
# Chromium watches the page of a real-time launch-local.sh --view advance. Label "system"; they
# need the fixture Viewer.NpmClientIsInstalled (tests/viewer).
if(TARGET igmpc-viewer AND IGMPC_VIEWER_FOXGLOVE_CLIENT)
  igmpc_process_tests(igmpc_viewer_system_tests system SOURCES viewer_test.cc
    PROPERTIES FIXTURES_REQUIRED igmpc_viewer_npm_client)
  add_dependencies(igmpc_viewer_system_tests igmpc-viewer)
  target_compile_definitions(igmpc_viewer_system_tests PRIVATE
    IGMPC_NODE="${IGMPC_NODE}" IGMPC_VIEWER_FOXGLOVE_CLIENT="${IGMPC_VIEWER_FOXGLOVE_CLIENT}")
endif()
