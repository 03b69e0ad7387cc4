#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs `igmpc bench --quick` and checks its files and the exactness of the exact planners: at
# every step of every workload, every exact planner (naive rollouts, exhaustive tree, branch and
# bound, on one or two threads) gives the same status and the same objective to the last digit.
# Timings are not checked. Usage: bench_test.sh IGMPC SOURCE_DIR
set -euo pipefail
igmpc=$1
cd "$2"
out=$(mktemp -d /tmp/igmpc-bench-test.XXXXXX)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$igmpc" bench --quick --out "$out/bench" >"$out/bench.log" 2>&1 \
  || { cat "$out/bench.log"; fail "igmpc bench --quick exited non-zero"; }

for file in bench.csv bench.md plans.csv report.html planning_time_vs_horizon.svg \
            planning_time_vs_robots.svg planning_time_vs_targets.svg nodes_vs_horizon.svg \
            nodes_vs_robots.svg anytime_profile.svg deadlines.csv deadline_lateness.svg; do
  [ -s "$out/bench/$file" ] || fail "$file missing or empty"
done
grep -q "<svg" "$out/bench/report.html" || fail "report.html has no figure"
grep -q "Targets (this run)" "$out/bench/bench.md" || fail "bench.md has no target table"

# plans.csv: section,robots,horizon,targets,step,variant,exact,status,objective,milliseconds,nodes
awk -F, 'NR > 1 && $7 == 1 {
           key = $1 "," $2 "," $3 "," $4 "," $5
           value = $8 "," $9
           if (key in first) {
             if (first[key] != value) { print "differs at " key ": " $6 " " value " vs " first[key]; bad = 1 }
             ++compared[key]
           } else {
             first[key] = value
           }
         }
         END {
           n = 0
           for (key in compared) ++n
           if (n < 40) { print "only " n " steps had two exact planners to compare"; bad = 1 }
           exit bad
         }' "$out/bench/plans.csv" || fail "exact planners disagree (plans.csv)"
# Every workload of the grid (45), SPLAM and coordinate descent planned every step.
[ "$(awk -F, 'NR > 1 && $1 == "geolocation" && $6 == "branch and bound"' "$out/bench/bench.csv" | wc -l)" -eq 45 ] \
  || fail "bench.csv: not every (n, N, m) has a branch and bound row"
grep -q '^splam,' "$out/bench/bench.csv" || fail "bench.csv: no SPLAM row"
grep -q '^anytime,' "$out/bench/bench.csv" || fail "bench.csv: no anytime row"
# The bench's own count of differing plans is zero everywhere.
awk -F, 'NR > 1 && $13 != "" && $13 != 0 {bad = 1} END {exit bad}' "$out/bench/bench.csv" \
  || fail "bench.csv: plans_differing is not zero"
# Deadlines: 2 teams x 2 planners x with and without Ipopt x 3 steps, each a row of
# robots,targets,planner,refine,deadline_s,step,milliseconds,late_ms,...
[ "$(awk -F, 'NR > 1' "$out/bench/deadlines.csv" | wc -l)" -eq 24 ] \
  || fail "deadlines.csv: not every planner was measured under a deadline"
grep -q "Planning under a deadline" "$out/bench/bench.md" || fail "bench.md has no deadline table"
echo "bench files and exactness: passed"
