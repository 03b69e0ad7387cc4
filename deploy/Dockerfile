# SPDX-License-Identifier: Apache-2.0
# The igmpc runtime on Debian 12 with the packages deploy/bootstrap.sh installs. Build from the
# repository root: docker build -f deploy/Dockerfile -t igmpc . (docker-compose.yml does).
FROM debian:bookworm

ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /igmpc

# Packages first, so editing the sources does not reinstall them.
COPY deploy/bootstrap.sh deploy/bootstrap.sh
RUN deploy/bootstrap.sh && rm -rf /var/lib/apt/lists/*

COPY . .
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DIGMPC_BUILD_TESTS=OFF -DIGMPC_BUILD_BENCH=OFF >/dev/null \
 && cmake --build build --target igmpc-simulator igmpc-agent igmpc-coordinator

ENV PATH=/igmpc/build/bin:$PATH
# Every container of a mission must use the same DDS domain (docker-compose.yml sets it).
ENV IGMPC_DDS_DOMAIN=0
CMD ["igmpc-simulator", "--help"]
