#!/usr/bin/env bash
# The distributed demo: installs what is missing (deploy/bootstrap.sh), configures and builds
# into build/ (as deploy/test.sh does, with the runtime switched on), then flies the paper's geolocation mission
# (2 UAVs, 3 targets, MPC with N = 5) distributed over Fast DDS through deploy/launch-local.sh:
# one simulator, one coordinator and one agent per UAV, each its own process. Prints the summary
# table and where the run record (and report.html, when the report tool can make one) are.
# Usage: deploy/demo-distributed.sh [launch-local.sh flags, for example --steps 20 or --mode realtime]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/deploy/bootstrap.sh"
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DIGMPC_BUILD_RUNTIME=ON \
  >build-configure.log 2>&1 || {
  cat build-configure.log >&2; exit 1; }
cmake --build build --parallel "$jobs" --target igmpc-simulator igmpc-agent igmpc-coordinator
cmake --build build --parallel "$jobs" --target igmpc >/dev/null 2>&1 || true

out="$root/runs/demo-geolocation-$(date +%Y%m%d-%H%M%S)"
echo "demo: the paper's geolocation mission, distributed (simulator, coordinator, 2 agents)"
"$root/deploy/launch-local.sh" scenarios/geolocation_paper.textproto --out "$out" "$@"

# A report of the distributed run, if this build's igmpc can make one from a run record.
if [ -x build/bin/igmpc ] && build/bin/igmpc report --help >/dev/null 2>&1; then
  build/bin/igmpc report "$out/run.json" --out "$out" >/dev/null 2>&1 || true
fi
if [ -f "$out/report.html" ]; then
  echo "report: $out/report.html"
else
  echo "report: none (build/bin/igmpc report did not write one); run record: $out/run.json"
fi
