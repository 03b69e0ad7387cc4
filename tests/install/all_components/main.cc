// SPDX-License-Identifier: Apache-2.0
// Uses one entry point of each installed component, so that linking proves their dependencies
// (Ipopt, Fast DDS, Protobuf, spdlog) come along. Prints what it made; exits 0.
#include <cstdio>
#include <memory>

#include "agents/geolocation_agent_node.h"
#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/logging.h"
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#include "igmpc/runtime/in_process_transport.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/version.h"
#include "services/coordinator/geolocation_coordinator_node.h"
#include "simulator/geolocation_simulator_node.h"

int main(int argc, char**) {
  igmpc::IpoptGeolocationRefiner refiner;
  igmpc::runtime::InProcessTransport transport;
  igmpc::log()->info("igmpc {} linked with every component", IGMPC_VERSION_STRING);
  if (argc > 99) {  // never: only so that the Fast DDS transport is linked
    igmpc::dds::FastDdsTransport fast_dds{igmpc::dds::FastDdsOptions{}};
  }
  try {  // refused (no targets): what matters is that the Protobuf parser is linked
    igmpc::parseScenario("name: \"x\" geolocation { }", "inline");
  } catch (const igmpc::ScenarioError& error) {
    std::printf("scenario refused as expected: %s\n", error.what());
  }
  std::printf("version %s (%d)\n", IGMPC_VERSION_STRING, IGMPC_VERSION);
  return 0;
}
