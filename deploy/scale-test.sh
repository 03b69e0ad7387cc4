#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Generates a geolocation scenario with N UAVs and M targets and runs it distributed
# (deploy/launch-local.sh), then prints the step times and message counts of the run.
#
# Usage: deploy/scale-test.sh --uavs N --targets M [flags]
#   --steps S        mission length (default 10)
#   --strategy S     greedy (default), mpc, fixed or random
#   --horizon H      for mpc (default 1)
#   --options K      roll options per UAV, 1 to 3 (default 3; the joint search grows as K^N)
#   --out DIR        run directory (default runs/scale-<N>x<M>-<pid>)
#   --timeout S      give up after S seconds (default 600)
#   --bin DIR        where the igmpc binaries are (default build/bin; also given to launch-local.sh)
#   any other flag   passed to launch-local.sh (for example --mode realtime)
# The scenario (`igmpc scenario team`): targets on a grid in the middle of the working area, UAVs
# on a circle around them flying tangentially at distinct altitudes (100 m + 10 m per UAV),
# everything else as the paper scenario (scenarios/geolocation_paper.textproto).
set -uo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

uavs=""
targets=""
steps=10
strategy=greedy
horizon=1
options=3
out=""
timeout=600
bin="$root/build/bin"
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,/^set -uo/p' "${BASH_SOURCE[0]}" | sed '$d' | grep -v SPDX- | sed 's/^# \{0,1\}//'; exit 0 ;;
    --uavs) uavs="$2"; shift 2 ;;
    --targets) targets="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --strategy) strategy="$2"; shift 2 ;;
    --horizon) horizon="$2"; shift 2 ;;
    --options) options="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --bin) bin="$2"; extra+=("$1" "$2"); shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
[[ "$uavs" =~ ^[0-9]+$ ]] && [ "$uavs" -ge 1 ] || { echo "scale-test: --uavs N (>= 1) expected" >&2; exit 2; }
[[ "$targets" =~ ^[0-9]+$ ]] && [ "$targets" -ge 1 ] || { echo "scale-test: --targets M (>= 1) expected" >&2; exit 2; }
[ "$options" -ge 1 ] && [ "$options" -le 3 ] || { echo "scale-test: --options in [1, 3]" >&2; exit 2; }
[ -n "$out" ] || out="$root/runs/scale-${uavs}x${targets}-$$"
mkdir -p "$out"
scenario="$out/scenario.textproto"

# The one generator of these scenarios (common/scenario/igmpc/scenario/team_scenario.h).
"$bin/igmpc" scenario team --uavs "$uavs" --targets "$targets" --steps "$steps" \
  --strategy "$strategy" --horizon "$horizon" --options "$options" --out "$scenario" ||
  { echo "scale-test: cannot generate the scenario with $bin/igmpc" >&2; exit 2; }

echo "scale-test: $uavs UAVs, $targets targets, $steps steps, $strategy (options $options) -> $out" >&2
"$root/deploy/launch-local.sh" "$scenario" --out "$out" --timeout "$timeout" --quiet "${extra[@]}"
status=$?

# Mean and max of a JSON array of numbers written one per line: array_stats FILE KEY.
array_stats() {
  awk -v key="\"$2\"" '
    index($0, key) && /\[/ { inside = 1; next }
    inside && /\]/ { inside = 0 }
    inside { gsub(/[ ,]/, ""); if ($0 != "") { v = $0 + 0; sum += v; count++; if (count == 1 || v > max) max = v } }
    END { if (count > 0) printf "%.4f %.4f %d", sum / count, max, count; else printf "nan nan 0" }
  ' "$1"
}
# Sum of every count under "published" (or "received") in the given report files, heartbeats
# aside (they come at a fixed rate per process, whatever the mission does).
message_total() {
  local which=$1; shift
  awk -v key="\"$which\"" '
    index($0, key) && /\{/ { inside = 1; next }
    inside && /\}/ { inside = 0 }
    inside && !/heartbeat/ { split($0, parts, ":"); gsub(/[ ,]/, "", parts[2]); sum += parts[2] }
    END { printf "%d", sum }
  ' "$@"
}
# The p50 and p99 (nearest rank) of a JSON array of numbers written one per line.
array_percentiles() {
  awk -v key="\"$2\"" '
    index($0, key) && /\[/ { inside = 1; next }
    inside && /\]/ { inside = 0 }
    inside { gsub(/[ ,]/, ""); if ($0 != "") print $0 }
  ' "$1" | sort -g | awk '{ v[NR] = $0 }
    END { if (NR == 0) { print "nan nan"; exit }
          r50 = int(0.50 * NR + 0.999999); r99 = int(0.99 * NR + 0.999999)
          printf "%.4f %.4f", v[r50 < 1 ? 1 : r50], v[r99 < 1 ? 1 : r99] }'
}
# "peak_rss_kib" of a process report, in MiB.
peak_mib() { awk '/"peak_rss_kib"/ { gsub(/[^0-9]/, ""); printf "%.1f", $0 / 1024 }' "$1"; }
# CPU time (user + system, every thread) of a process from its first step to its end
# ("mission_cpu_seconds" of its report) per step of the run, in ms.
cpu_ms_per_step() {
  awk -v steps="$2" '
    /"mission_cpu_seconds"/ { split($0, parts, ":"); gsub(/[ ,]/, "", parts[2]); sum = parts[2] + 0; found = 1 }
    END { if (found && sum >= 0 && steps > 0) printf "%.2f", 1000 * sum / steps; else printf "nan" }
  ' "$1"
}
reports=("$out"/simulator.json "$out"/coordinator.json "$out"/agent-*.json)
read -r step_mean step_max step_count < <(array_stats "$out/simulator.json" step_wall_seconds)
read -r plan_mean plan_max _ < <(array_stats "$out/coordinator.json" planning_wall_seconds)
read -r loop_mean loop_max _ < <(array_stats "$out/coordinator.json" loop_wall_seconds)
published=$(message_total published "${reports[@]}")
received=$(message_total received "${reports[@]}")
printf 'uavs %d targets %d steps %d status %d\n' "$uavs" "$targets" "$step_count" "$status"
read -r step_p50 step_p99 < <(array_percentiles "$out/simulator.json" step_wall_seconds)
printf 'step wall time   mean %s s  max %s s  p50 %s s  p99 %s s\n' "$step_mean" "$step_max" \
  "$step_p50" "$step_p99"
printf 'planning         mean %s s  max %s s\n' "$plan_mean" "$plan_max"
printf 'loop (no plan)   mean %s s  max %s s   plans out -> fused estimate of the next step in\n' \
  "$loop_mean" "$loop_max"
printf 'messages         %d published, %d received (%s per step published; heartbeats aside)\n' "$published" \
  "$received" "$(awk -v p="$published" -v s="$step_count" 'BEGIN { if (s > 0) printf "%.1f", p / s; else print "nan" }')"
agent_peak=$(for report in "$out"/agent-*.json; do peak_mib "$report"; echo; done | sort -g | tail -1)
printf 'peak memory      simulator %s MiB, coordinator %s MiB, largest agent %s MiB\n' \
  "$(peak_mib "$out/simulator.json")" "$(peak_mib "$out/coordinator.json")" "$agent_peak"
read -r agent_cpu_mean agent_cpu_max < <(for report in "$out"/agent-*.json; do
  cpu_ms_per_step "$report" "$step_count"; echo; done |
  awk '{ sum += $1; if (NR == 1 || $1 > max) max = $1 } END { printf "%.2f %.2f", sum / NR, max }')
printf 'cpu per step     simulator %s ms, coordinator %s ms, agents mean %s ms (max %s ms); user + system, from step 0 on\n' \
  "$(cpu_ms_per_step "$out/simulator.json" "$step_count")" \
  "$(cpu_ms_per_step "$out/coordinator.json" "$step_count")" "$agent_cpu_mean" "$agent_cpu_max"
exit $status
