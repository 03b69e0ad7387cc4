#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian 12 package igmpc needs to build, test and run. Idempotent: quiet when all
# packages are already present. Must run as root (or with sudo available).
set -euo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi

PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang-format
  libeigen3-dev libspdlog-dev libfmt-dev libcli11-dev
  libprotobuf-dev protobuf-compiler
  coinor-libipopt-dev
  libfastrtps-dev libfastcdr-dev fastdds-tools fastddsgen
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium libxml2-utils doxygen
  iproute2 procps
  docker-compose nlohmann-json3-dev nftables openssl
  libboost-dev nodejs
  clang libclang-rt-14-dev
)

missing=()
for package in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
# The viewer's Foxglove test runs the npm client (tests/viewer): Debian's npm, unless the nodejs
# installed brings its own (NodeSource's does; Debian's npm would conflict with it).
command -v npm >/dev/null 2>&1 || missing+=(npm)
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "bootstrap: missing packages: ${missing[*]}" >&2
    echo "bootstrap: run as root (or install sudo) so they can be installed with apt-get" >&2
    exit 1
  fi
else
  SUDO=""
fi

echo "bootstrap: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
log=$(mktemp /tmp/igmpc-bootstrap.XXXXXX.log)
if ! { $SUDO apt-get update -qq && \
       $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  echo "bootstrap: apt-get failed; last lines of $log:" >&2
  tail -n 20 "$log" >&2
  exit 1
fi
echo "bootstrap: done"
