#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's first command: installs what is missing (deploy/bootstrap.sh), configures and
# builds into build/ (as deploy/test.sh does), then flies the paper's geolocation mission
# (2 UAVs, 3 targets, MPC with N = 5, EETS refined by Ipopt) distributed over Fast DDS through
# deploy/launch-local.sh: one simulator, one coordinator and one agent per UAV, each its own
# process. Writes the figures and report.html of the run beside its record, then prints the
# summary table.
# Usage: deploy/demo.sh [launch-local.sh flags, for example --steps 100 --seed 3 --mode realtime]
#        deploy/demo.sh --help | --version
set -euo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi
case "${1:-}" in  # only this text: no bootstrap, no build
  -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | grep -v SPDX- | sed 's/^# \{0,1\}//'; exit 0 ;;
esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/deploy/bootstrap.sh"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON \
  >build-configure.log 2>&1 || { cat build-configure.log >&2; exit 1; }
cmake --build build --parallel "$(nproc)" \
  --target igmpc igmpc-simulator igmpc-agent igmpc-coordinator

out="$root/runs/demo-geolocation-$(date +%Y%m%d-%H%M%S)"
echo "demo: the paper's geolocation mission, distributed (simulator, coordinator, 2 agents)"
"$root/deploy/launch-local.sh" scenarios/geolocation_paper.textproto --refine ipopt \
  --out "$out" "$@"
