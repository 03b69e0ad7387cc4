#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The exit-code convention (README.md, "Exit codes"): 0 done, 1 failed, 2 usage or input error,
# 3 mission incomplete, 130 interrupted.
#   - igmpc: an unknown subcommand exits 2 and names the closest one; --help exits 0.
#   - the runtime binaries' --help leaves out the fault-injection flags; --help-faults exits 0
#     and lists them.
#   - igmpc-agent without --robot, igmpc-simulator without SCENARIO, an unknown flag: 2 (CLI11
#     alone would exit 106, 105, 109), with CLI11's message.
#   - igmpc run interrupted: 130, and its run.json holds the steps done, marked interrupted.
#   - igmpc-simulator waiting for its agents: SIGINT exits 130, SIGTERM 3 (stopped before the
#     mission completed).
# Usage: exit_codes_test.sh SOURCE_DIR BIN_DIR WORK_DIR
set -uo pipefail
source=$1 bin=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "exit_codes_test: FAIL: $*" >&2; exit 1; }
scenario=$source/scenarios/geolocation_paper.textproto

expect() {  # expect CODE PATTERN COMMAND...: exit CODE, output matching PATTERN (grep -E)
  local code=$1 pattern=$2
  shift 2
  local output
  output=$("$@" 2>&1)
  local got=$?
  [ "$got" = "$code" ] || fail "$* exited $got, not $code: $output"
  grep -qE -- "$pattern" <<<"$output" || fail "$*: '$output' does not match '$pattern'"
}
expect 2 "^igmpc: unknown subcommand 'runn'; did you mean 'run'\\?" "$bin/igmpc" runn x.textproto
expect 2 "^igmpc: unknown subcommand 'experimnt'; did you mean 'experiment'\\?" \
  "$bin/igmpc" experimnt table2
expect 2 "^igmpc: unknown subcommand 'qqqqqqq' \\(igmpc --help lists the subcommands\\)$" \
  "$bin/igmpc" qqqqqqq
expect 0 "Subcommands:" "$bin/igmpc" --help
expect 2 "--robot is required" "$bin/igmpc-agent" "$scenario"
expect 2 "scenario is required" "$bin/igmpc-simulator"
expect 2 "--no-such-flag" "$bin/igmpc-coordinator" "$scenario" --no-such-flag
expect 0 "--robot" "$bin/igmpc-agent" --help
expect 2 "give the mission's SCENARIO file, or --replay run.json" "$bin/igmpc-viewer"
expect 2 "--replay: File does not exist" "$bin/igmpc-viewer" --replay /no/such/run.json
expect 0 "--speed" "$bin/igmpc-viewer" --help
# The fault-injection flags are not part of the everyday --help; --help-faults shows them.
for process in igmpc-agent igmpc-coordinator igmpc-simulator; do
  expect 0 "--help-faults" "$bin/$process" --help
  ! "$bin/$process" --help 2>&1 | grep -q -- "--inject-" || fail "$process --help lists --inject-*"
  expect 0 "^Fault injection" "$bin/$process" --help-faults
  expect 0 "--inject-delay-ms" "$bin/$process" --help-faults
done
# deploy/demo.sh --help prints its usage and does nothing else (no bootstrap, no build): at once.
expect 0 "^Usage: deploy/demo.sh" timeout 10 "$source/deploy/demo.sh" --help

# Interrupted while it waits for agents that never come: in DDS domain 231, which no other test
# uses (tests/system/test_domain.h takes 100 to 229), over UDP only.
interrupt() {  # interrupt SIGNAL CODE
  local log=$work/simulator-$1.log
  "$bin/igmpc-simulator" "$scenario" --domain 231 --network udp --startup-timeout 60 \
    --rejoin-after 0 --log-level debug >"$log" 2>&1 &
  local pid=$!
  # Signalled once it has joined the domain (its handlers are installed before), however slow
  # the build (sanitizers) starts.
  local started=0
  while ! grep -q 'fastdds: writer of .* ready' "$log" && [ $started -lt 600 ]; do
    sleep 0.1; started=$((started + 1))
  done
  [ $started -lt 600 ] || { kill -KILL "$pid"; cat "$log" >&2; fail "igmpc-simulator never joined"; }
  kill -"$1" "$pid"
  local waited=0
  while kill -0 "$pid" 2>/dev/null && [ $waited -lt 100 ]; do sleep 0.1; waited=$((waited + 1)); done
  kill -0 "$pid" 2>/dev/null && { kill -KILL "$pid"; fail "igmpc-simulator ignored SIG$1"; }
  wait "$pid"
  local got=$?
  [ "$got" = "$2" ] || { cat "$log" >&2; fail "igmpc-simulator after SIG$1 exited $got, not $2"; }
}
interrupt INT 130
interrupt TERM 3

# `igmpc run` interrupted mid-mission still writes its record: the steps done, marked interrupted.
run_out=$work/interrupted-run
"$bin/igmpc" run "$scenario" --steps 1000000 --out "$run_out" --log-level warn \
  >"$work/interrupted-run.log" 2>&1 &
run_pid=$!
sleep 2
kill -INT "$run_pid"
wait "$run_pid"
got=$?
[ "$got" = 130 ] || { cat "$work/interrupted-run.log" >&2; fail "igmpc run after SIGINT exited $got, not 130"; }
grep -q '"interrupted":true' "$run_out/run.json" \
  || fail "igmpc run after SIGINT: run.json is not marked interrupted"
grep -q '"planned_steps":1000000' "$run_out/run.json" \
  || fail "igmpc run after SIGINT: run.json does not say how many steps were asked for"
grep -qE '"steps":[1-9][0-9]*,' "$run_out/run.json" \
  || fail "igmpc run after SIGINT: run.json holds no step"
grep -q "interrupted after" "$work/interrupted-run.log" \
  || { cat "$work/interrupted-run.log" >&2; fail "igmpc run after SIGINT: no line saying so"; }
"$bin/igmpc" report "$run_out" >"$work/interrupted-report.log" 2>&1 \
  || { cat "$work/interrupted-report.log" >&2; fail "igmpc report of an interrupted record"; }
echo "exit_codes_test: usage errors 2, unknown subcommand named with the closest, SIGINT 130, SIGTERM 3, an interrupted igmpc run writes its steps"
