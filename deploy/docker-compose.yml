# SPDX-License-Identifier: Apache-2.0
# The distributed geolocation mission of the paper (2 UAVs, 3 targets, N = 5), one container per
# process, on one bridge network. Run where Docker exists:
#   docker-compose -f deploy/docker-compose.yml up --build --abort-on-container-exit
# The run record and logs land in ./runs/compose (run.json from the coordinator; the standby
# coordinator's, a hot spare the agents follow if the coordinator dies, in
# ./runs/compose/standby: docs/reliability.md). Containers do not share /dev/shm, so every
# process uses UDPv4 only (--network udp). Discovery goes through two Fast DDS discovery servers,
# services of their own (fast-discovery-server, ids 0 and 1), as on a fleet across hosts and
# networks where multicast does not reach every robot (docs/runtime.md, "A fleet across hosts
# and networks (no multicast)"): every process is their client through ROS_DISCOVERY_SERVER,
# which names them in the order of their ids, and either one is enough. One agent service per
# robot of the scenario: to fly more robots, copy an agent service and change its --robot (the
# `x-agent` anchor holds everything else).
version: "3.8"

x-image: &image
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  image: igmpc:latest
  networks:
    - igmpc

x-igmpc: &igmpc
  <<: *image
  environment:
    IGMPC_DDS_DOMAIN: "7"
    # Discovery through the servers only (no multicast): server 0 first, server 1 second.
    ROS_DISCOVERY_SERVER: "discovery-server-0:11811;discovery-server-1:11811"
  volumes:
    - ../runs/compose:/igmpc/runs/compose

x-agent: &agent
  <<: *igmpc
  depends_on:
    - simulator

services:
  # Each listens on its own service name (Docker's DNS gives its address on the network).
  discovery-server-0:
    <<: *image
    command: ["fast-discovery-server", "-i", "0", "-l", "discovery-server-0", "-p", "11811"]

  discovery-server-1:
    <<: *image
    command: ["fast-discovery-server", "-i", "1", "-l", "discovery-server-1", "-p", "11811"]

  simulator:
    <<: *igmpc
    depends_on:
      - discovery-server-0
      - discovery-server-1
    command: ["igmpc-simulator", "scenarios/geolocation_paper.textproto",
              "--network", "udp", "--out", "runs/compose", "--expect-standby"]

  coordinator:
    <<: *igmpc
    depends_on:
      - simulator
    command: ["igmpc-coordinator", "scenarios/geolocation_paper.textproto",
              "--network", "udp", "--out", "runs/compose"]

  standby:
    <<: *igmpc
    depends_on:
      - simulator
    command: ["igmpc-coordinator", "scenarios/geolocation_paper.textproto", "--standby",
              "--network", "udp", "--out", "runs/compose/standby"]

  agent-0:
    <<: *agent
    command: ["igmpc-agent", "scenarios/geolocation_paper.textproto", "--robot", "0",
              "--network", "udp", "--out", "runs/compose"]

  agent-1:
    <<: *agent
    command: ["igmpc-agent", "scenarios/geolocation_paper.textproto", "--robot", "1",
              "--network", "udp", "--out", "runs/compose"]

networks:
  igmpc:
    driver: bridge
