#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs tiny versions of `igmpc experiment table1` and `table2` and checks their files and
# invariants: every trial present, Ratio(greedy) = 1, no constraint violation, figures and a
# report with inline SVG. Usage: experiment_test.sh IGMPC SOURCE_DIR
set -euo pipefail
igmpc=$1
cd "$2"
out=$(mktemp -d /tmp/igmpc-experiment-test.XXXXXX)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$igmpc" experiment table2 --trials 2 --steps 4,8 --horizons 2 --jobs 2 --out "$out/t2" >"$out/t2.log" 2>&1 \
  || { cat "$out/t2.log"; fail "table2 exited non-zero"; }
"$igmpc" experiment table1 --trials 2 --steps 12 --horizons 3 --jobs 2 --out "$out/t1" >"$out/t1.log" 2>&1 \
  || { cat "$out/t1.log"; fail "table1 exited non-zero"; }

for dir in t1 t2; do
  for file in results.csv table.md report.html ratio_vs_horizon.svg; do
    [ -s "$out/$dir/$file" ] || fail "$dir/$file missing or empty"
  done
  grep -q "<svg" "$out/$dir/report.html" || fail "$dir/report.html has no figure"
  ls "$out/$dir"/paths-*.svg >/dev/null 2>&1 || fail "$dir has no path figures"
done
# table2: 3 variants (fixed, greedy, N=2) x 2 trials; table1: 4 noise levels x 3 variants x 2.
[ "$(($(wc -l <"$out/t2/results.csv") - 1))" -eq 6 ] || fail "table2 results.csv rows"
[ "$(($(wc -l <"$out/t1/results.csv") - 1))" -eq 24 ] || fail "table1 results.csv rows"
grep -E '^\| 1 \(greedy\) \| 4 \| 3 \| [0-9.]+ ± [0-9.]+ \| 1\.00 \|' "$out/t2/table.md" >/dev/null \
  || fail "table2: greedy ratio is not 1.00"
grep -E '^\| 1 \(greedy\) \|' "$out/t1/table.md" | grep -qE '\| 1\.00( |\|)' \
  || fail "table1: greedy R is not 1.00"
# No trial violated a constraint (the violations column of results.csv is all zero).
awk -F, 'NR>1 && $7 != 0 {bad=1} END {exit bad}' "$out/t2/results.csv" \
  || fail "table2: a trial violated a constraint"
awk -F, 'NR>1 && $7 != 0 {bad=1} END {exit bad}' "$out/t1/results.csv" \
  || fail "table1: a trial violated a constraint"
# table1's own columns: two levels, one of them the paper's (paper values beside it only), with
# the scenario's P(0) at both; a malformed level is refused before anything runs.
"$igmpc" experiment table1 --trials 2 --steps 12 --horizons 3 --jobs 2 --noise-levels 0.03/3,0.12/12 \
  --initial-covariance scenario --out "$out/t1levels" >"$out/t1levels.log" 2>&1 \
  || { cat "$out/t1levels.log"; fail "table1 --noise-levels exited non-zero"; }
[ "$(($(wc -l <"$out/t1levels/results.csv") - 1))" -eq 12 ] || fail "table1 --noise-levels rows"
grep -q '| Trc 0.03/3 | R 0.03/3 | Trc 0.12/12 | R 0.12/12 |' "$out/t1levels/table.md" \
  || fail "table1 --noise-levels: header"
grep -E '^\| 1 \(greedy\) \|' "$out/t1levels/table.md" | head -1 \
  | grep -qE '^\| 1 \(greedy\) \| [0-9.]+ ± [0-9.]+ \(0\.0057\) \| 1\.00 \(1\.00\) \| [0-9.]+ ± [0-9.]+ \| 1\.00 \|' \
  || fail "table1 --noise-levels: paper values beside the paper's level only"
grep -q "the scenario&#39;s initial_pose_stddev at every level" "$out/t1levels/report.html" \
  || fail "table1 --initial-covariance scenario: not in the report"
# Resuming with a setting that changes the trials is refused, and nothing in the directory changes.
cp "$out/t1levels/results.csv" "$out/t1levels.csv"
status=0
"$igmpc" experiment table1 --trials 2 --steps 12 --horizons 3 --jobs 2 --noise-levels 0.03/3,0.12/12 \
  --initial-covariance scenario --simulated-noise-scale 0 --out "$out/t1levels" >"$out/t1mixed.log" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "settings.txt:6: these trials were run with other settings" "$out/t1mixed.log" \
  && cmp -s "$out/t1levels/results.csv" "$out/t1levels.csv" \
  || { cat "$out/t1mixed.log"; fail "a resume with another --simulated-noise-scale was not refused"; }
# So is a directory of another build (its rows may be another planner's): the same command, with
# the settings of a build at another commit.
sed -i '1s/commit [0-9a-z]*/commit 0123456789abcdef/' "$out/t1levels/settings.txt"
status=0
"$igmpc" experiment table1 --trials 2 --steps 12 --horizons 3 --jobs 2 --noise-levels 0.03/3,0.12/12 \
  --initial-covariance scenario --out "$out/t1levels" >"$out/t1build.log" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "settings.txt:1: these trials were run with other settings" "$out/t1build.log" \
  && cmp -s "$out/t1levels/results.csv" "$out/t1levels.csv" \
  || { cat "$out/t1build.log"; fail "a resume of another build's trials was not refused"; }
status=0
"$igmpc" experiment table1 --noise-levels 0.03 --out "$out/bad" >"$out/bad.log" 2>&1 || status=$?
[ "$status" -eq 2 ] && grep -q "noise level '0.03': expected VELOCITY_VARIANCE/TURN_RATE_VARIANCE" "$out/bad.log" \
  && [ ! -e "$out/bad" ] || { cat "$out/bad.log"; fail "a malformed --noise-levels was not refused"; }
# Resume: a second run reuses every trial and runs none again.
"$igmpc" experiment table2 --trials 2 --steps 4,8 --horizons 2 --out "$out/t2" >"$out/t2b.log" 2>&1
grep -q "6 of 6 trials already in" "$out/t2b.log" || fail "table2 did not resume"
[ "$(($(wc -l <"$out/t2/results.csv") - 1))" -eq 6 ] || fail "resume duplicated rows"
echo "experiment files and invariants: 5 passed, 0 failed"
