#!/usr/bin/env bash
# The README's first command: installs what is missing (deploy/bootstrap.sh), configures and
# builds into build/ (as deploy/test.sh does), then flies the paper's geolocation mission
# (2 UAVs, 3 targets, MPC with N = 5) and prints its summary and the path of report.html.
# The distributed runtime (simulator, agents, coordinator over Fast DDS) is not in this build
# yet, so the mission runs in one process with the same core (igmpc run).
# Usage: deploy/demo.sh [igmpc run flags, for example --steps 100 --seed 3]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/deploy/bootstrap.sh"
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >build-configure.log 2>&1 || {
  cat build-configure.log >&2; exit 1; }
cmake --build build --parallel "$jobs" --target igmpc

out="$root/runs/demo-geolocation-$(date +%Y%m%d-%H%M%S)"
echo "demo: the paper's geolocation mission (2 UAVs, 3 targets, MPC N = 5), in one process"
build/bin/igmpc run scenarios/geolocation_paper.textproto --strategy mpc --horizon 5 --out "$out" "$@"
