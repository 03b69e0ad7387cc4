# SPDX-License-Identifier: Apache-2.0
# The distributed geolocation mission of the paper (2 UAVs, 3 targets, N = 5), one container per
# process, on one bridge network. Run where Docker exists:
#   docker-compose -f deploy/docker-compose.yml up --build --abort-on-container-exit
# The run record and logs land in ./runs/compose (run.json from the coordinator; the standby
# coordinator's, a hot spare the agents follow if the coordinator dies, in
# ./runs/compose/standby: docs/reliability.md). Containers do
# not share /dev/shm, so every process uses UDPv4 only (--network udp); discovery is Fast DDS's
# default multicast, which a bridge network carries. One agent service per robot of the
# scenario: to fly more robots, copy an agent service and change its --robot (the `x-agent`
# anchor holds everything else).
version: "3.8"

x-igmpc: &igmpc
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  image: igmpc:latest
  environment:
    IGMPC_DDS_DOMAIN: "7"
  volumes:
    - ../runs/compose:/igmpc/runs/compose
  networks:
    - igmpc

x-agent: &agent
  <<: *igmpc
  depends_on:
    - simulator

services:
  simulator:
    <<: *igmpc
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
