# The distributed runtime's tests.
#   igmpc_runtime_tests: the adapter and the runtimes in one process (in-process transport, Fast
#                        DDS loopback, datagram faults between two participants). Fast.
#   igmpc_system_tests:  real processes over real Fast DDS (launch-local.sh, network namespaces,
#                        fault injection, docker-compose config). Label "system".
#   igmpc_fault_tests:   processes killed, hung and restarted, packet loss in network
#                        namespaces, datagrams delayed, duplicated and reordered
#                        (docs/reliability.md). Label "fault".
#   igmpc_security_tests: the same with DDS-Security on (docs/security.md). Label "security".
find_package(nlohmann_json 3 REQUIRED)

add_executable(igmpc_runtime_tests
  adapter_test.cc
  datagram_fault_transport_test.cc
  in_process_runtime_test.cc
)
target_compile_definitions(igmpc_runtime_tests PRIVATE IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(igmpc_runtime_tests PRIVATE
  igmpc_simulator_node igmpc_agent_node igmpc_coordinator_node igmpc::dds igmpc::scenario
  GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_runtime_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS runtime TIMEOUT 300)

# Test tool: publishes malformed contributions on the real topic (links only the adapter).
add_executable(igmpc-fault-injector fault_injector_main.cc)
target_link_libraries(igmpc-fault-injector PRIVATE igmpc::dds CLI11::CLI11 igmpc_warnings)

# A test executable whose tests start real processes: the binaries are built with it, and its
# tests run one at a time (RUN_SERIAL), so they neither starve each other on a small machine nor
# see each other's /dev/shm files. Each test starts 4 to 10 processes.
function(igmpc_process_tests name label)
  add_executable(${name} ${ARGN} system_test_support.cc)
  target_compile_definitions(${name} PRIVATE
    IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IGMPC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    IGMPC_TEST_RUNS_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
  target_link_libraries(${name} PRIVATE
    igmpc::scenario nlohmann_json::nlohmann_json GTest::gtest_main igmpc_warnings)
  add_dependencies(${name}
    igmpc-simulator igmpc-agent igmpc-coordinator igmpc-fault-injector igmpc)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${label} TIMEOUT 240 RUN_SERIAL TRUE)
endfunction()

igmpc_process_tests(igmpc_system_tests system system_test.cc)
igmpc_process_tests(igmpc_fault_tests fault fault_test.cc datagram_fault_test.cc)
igmpc_process_tests(igmpc_security_tests security security_test.cc)
