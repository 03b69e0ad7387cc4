#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs one mission distributed over Fast DDS on this host: the simulator, the coordinator
# (geolocation only) and one agent per robot of the scenario, each a separate process. Waits for
# the end, collects every log and output file into one run directory, writes the run's figures
# and report.html there (`igmpc report`) and prints a summary. On
# Ctrl-C (SIGINT) or SIGTERM it stops every process it started and removes the shared-memory
# files Fast DDS leaves behind, so nothing of the run survives it. docs/runtime.md describes the
# processes and topics.
#
# Usage: deploy/launch-local.sh SCENARIO [flags]
#   --out DIR            run directory (default runs/distributed-<scenario>-<date>-<pid>)
#   --mode MODE          lockstep (default; deterministic) or realtime
#   --domain N           DDS domain id (default: one in 20-219 no other launch on this host holds:
#                        each launch locks its domain, /tmp/igmpc-domains/N.lock, while it runs)
#   --run-id ID          names the launch (default: date, time and this script's PID); processes
#                        drop samples of any other launch's mission on their domain
#   --network NET        shm (default) or udp (UDPv4 only)
#   --no-coordinator     geolocation without the coordinator: agents fly on their fallback
#   --refine R           ipopt or none (coordinator)
#   --steps N, --seed S, --strategy S, --horizon N, --options K
#                        scenario overrides, given to every process (as `igmpc run` takes them)
#   --timeout SECONDS    stop everything after this long (exit 124); default none
#   --bin DIR            where the igmpc-* binaries are (default build/bin)
#   --qos FILE           QoS profiles (default deploy/fastdds_profiles.xml)
#   --secure DIR         DDS-Security (authentication, access control, encryption) for every
#                        process with the PKI in DIR; a missing or empty DIR is first filled by
#                        deploy/security/make-test-pki.sh for the scenario's robots
#                        (docs/security.md)
#   --external NAME      do not start process NAME (coordinator, standby or agent-ID): it runs elsewhere
#                        (on the robot, or under a fault test). The others still wait for it;
#                        DIR/NAME.command holds the command line to start it with (repeatable)
#   --core-netns NS      run the simulator and coordinator inside network namespace NS
#   --coordinator-netns NS
#                        run the coordinator inside NS instead (default: the --core-netns one)
#   --standby-netns NS   run the standby coordinator inside NS (default: the coordinator's)
#   --agent-netns NS     run the agents inside network namespace NS
#   --agent-netns-of ID NS
#                        run agent ID inside NS instead (default: the --agent-netns one;
#                        repeatable), as robots on hosts of their own
#   --simulator-arg A, --coordinator-arg A, --agent-arg A
#                        one extra argument for those processes (repeatable)
#   --standby            geolocation: also start a hot standby coordinator (process "standby",
#                        files in DIR/standby/): it fuses and plans every step, and the agents
#                        follow it when the coordinator dies or hangs (docs/reliability.md). The
#                        simulator waits for it before step 0. run.json is the standby's when
#                        the coordinator's record is missing or not whole (that one is kept as
#                        run-primary.json)
#   --view               geolocation: also start igmpc-viewer (read-only: the live web page and
#                        Foxglove on one port, docs/viewer.md) and print its URL; the simulator
#                        holds step 0 until the viewer hears the whole mission (--wait-for-viewer,
#                        igmpc-viewer --announce), so it shows every step. The viewer ends with
#                        the mission. Not with --secure
#   --view-port P        the viewer's TCP port (default 8765)
#   --log-level L        trace, debug, info (default), warn, error
#   --quiet              no summary table (and, in real time, no line per step on stderr)
# Exit status: 0 when every process finished its mission, 124 on --timeout, 130 on Ctrl-C,
# otherwise 1.
set -uo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() { sed -n '2,/^set -uo/p' "${BASH_SOURCE[0]}" | sed '$d' | grep -v SPDX- | sed 's/^# \{0,1\}//'; }

scenario=""
out=""
mode="lockstep"
domain=""
run_id=""
network="shm"
coordinator=1
standby=0
bin="$root/build/bin"
qos="$root/deploy/fastdds_profiles.xml"
timeout=""
core_netns=""
agent_netns=""
declare -A agent_netns_of=()  # robot id -> namespace
coordinator_netns=""
standby_netns=""
log_level="info"
secure=""
quiet=0
overrides=()
simulator_args=()
coordinator_args=()
agent_args=()
external=()
view=0
view_port=8765
viewer_pid=""

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --out) out="$2"; shift 2 ;;
    --mode) mode="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --run-id) run_id="$2"; shift 2 ;;
    --network) network="$2"; shift 2 ;;
    --no-coordinator) coordinator=0; shift ;;
    --standby) standby=1; shift ;;
    --refine) coordinator_args+=(--refine "$2"); shift 2 ;;
    --steps|--seed|--strategy|--horizon|--options) overrides+=("$1" "$2"); shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --qos) qos="$2"; shift 2 ;;
    --secure) secure="$2"; shift 2 ;;
    --external) external+=("$2"); shift 2 ;;
    --core-netns) core_netns="$2"; shift 2 ;;
    --agent-netns) agent_netns="$2"; shift 2 ;;
    --agent-netns-of)
      [ $# -ge 3 ] || { echo "launch-local: --agent-netns-of ID NS" >&2; exit 2; }
      agent_netns_of[$2]="$3"; shift 3 ;;
    --coordinator-netns) coordinator_netns="$2"; shift 2 ;;
    --standby-netns) standby_netns="$2"; shift 2 ;;
    --simulator-arg) simulator_args+=("$2"); shift 2 ;;
    --coordinator-arg) coordinator_args+=("$2"); shift 2 ;;
    --agent-arg) agent_args+=("$2"); shift 2 ;;
    --view) view=1; shift ;;
    --view-port) view_port="$2"; shift 2 ;;
    --log-level) log_level="$2"; shift 2 ;;
    --quiet) quiet=1; shift ;;
    -*) echo "launch-local: unknown flag $1 (see --help)" >&2; exit 2 ;;
    *)
      if [ -n "$scenario" ]; then echo "launch-local: one scenario expected" >&2; exit 2; fi
      scenario="$1"; shift ;;
  esac
done
[ -n "$scenario" ] || { echo "launch-local: SCENARIO missing (see --help)" >&2; exit 2; }
# A relative path missing from here may name a shipped scenario: scenarios/... of this checkout,
# as the binaries look for it (README.md, "Installing igmpc ...").
if [ ! -e "$scenario" ] && [ "${scenario#/}" = "$scenario" ] && [ -f "$root/$scenario" ]; then
  scenario=$root/$scenario
fi
[ -f "$scenario" ] || { echo "launch-local: $scenario: no such file" >&2; exit 2; }
for tool in igmpc-simulator igmpc-agent igmpc-coordinator; do
  [ -x "$bin/$tool" ] || { echo "launch-local: $bin/$tool missing: build first" >&2; exit 2; }
done
case "$mode" in lockstep|realtime) ;; *) echo "launch-local: --mode lockstep|realtime" >&2; exit 2 ;; esac
# The domain: a lock on /tmp/igmpc-domains/N.lock for as long as this launch (and the processes
# it starts, which inherit the descriptor) runs. A default one is one no other launch holds; a
# chosen one that another launch holds is used anyway, with a warning: the two missions still
# do not mix (every sample carries its mission's tag), but they share the domain's traffic.
domain_locks=${TMPDIR:-/tmp}/igmpc-domains
mkdir -p "$domain_locks" 2>/dev/null && chmod 1777 "$domain_locks" 2>/dev/null
lock_domain() {
  # (The group keeps the redirection of stderr from outliving the exec.)
  { exec {domain_fd}>>"$domain_locks/$1.lock"; } 2>/dev/null || return 1
  flock -n "$domain_fd" && return 0
  exec {domain_fd}>&-
  return 1
}
if [ -z "$domain" ]; then
  for i in $(seq 0 199); do
    candidate=$(( ($$ + i) % 200 + 20 ))
    if lock_domain "$candidate"; then domain=$candidate; break; fi
  done
  [ -n "$domain" ] || { echo "launch-local: every DDS domain 20-219 is held by another launch ($domain_locks)" >&2; exit 1; }
elif ! lock_domain "$domain"; then
  echo "launch-local: warning: DDS domain $domain is in use by another launch on this host; the missions are kept apart by their run ids but share its traffic" >&2
fi
[ -n "$run_id" ] || run_id="$(date -u +%Y%m%dT%H%M%SZ)-$$"

# The mission kind and its robots, with the overrides applied.
if ! robots_line=$("$bin/igmpc-simulator" "$scenario" "${overrides[@]}" --list-robots \
                   --log-level error); then
  echo "launch-local: $scenario does not load" >&2
  exit 2
fi
read -r kind robots <<<"$robots_line"
name=$(basename "$scenario"); name=${name%%.*}
for robot in "${!agent_netns_of[@]}"; do
  if [[ " $robots " != *" $robot "* ]]; then
    echo "launch-local: --agent-netns-of $robot: no robot $robot in $name (robots: $robots)" >&2
    exit 2
  fi
done
[ -n "$out" ] || out="$root/runs/distributed-$name-$(date +%Y%m%d-%H%M%S)-$$"
mkdir -p "$out" || { echo "launch-local: cannot create $out" >&2; exit 1; }
out=$(cd "$out" && pwd)

common=("$scenario" --domain "$domain" --run-id "$run_id" --network "$network" --mode "$mode"
        --qos "$qos" --out "$out" --log-level "$log_level" "${overrides[@]}")
if [ -n "$secure" ]; then
  if [ ! -d "$secure" ] || [ -z "$(ls -A "$secure" 2>/dev/null)" ]; then
    # Identities for the scenario's robots only (not 0 .. the highest id: one huge id would ask
    # for billions of certificates).
    if ! "$root/deploy/security/make-test-pki.sh" "$secure" --robot-ids "${robots// /,}" \
         >"$out/make-test-pki.log" 2>&1; then
      echo "launch-local: make-test-pki.sh failed (see $out/make-test-pki.log)" >&2
      exit 1
    fi
  fi
  secure=$(cd "$secure" && pwd)
  common+=(--secure "$secure")
fi
core_prefix=(); [ -z "$core_netns" ] || core_prefix=(ip netns exec "$core_netns")
agent_prefix=(); [ -z "$agent_netns" ] || agent_prefix=(ip netns exec "$agent_netns")
coordinator_prefix=("${core_prefix[@]}")
[ -z "$coordinator_netns" ] || coordinator_prefix=(ip netns exec "$coordinator_netns")
standby_prefix=("${coordinator_prefix[@]}")
[ -z "$standby_netns" ] || standby_prefix=(ip netns exec "$standby_netns")

pids=()
names=()
progress_pid=""  # the real-time progress lines' follower
is_external() {
  local name
  for name in "${external[@]}"; do [ "$name" = "$1" ] && return 0; done
  return 1
}
start_process() {  # start_process NAME COMMAND...
  local process=$1; shift
  if is_external "$process"; then
    printf '%q ' "$@" >"$out/$process.command"; echo >>"$out/$process.command"
    return
  fi
  "$@" >"$out/$process.log" 2>&1 &
  pids+=($!)
  names+=("$process")
}

stopping=0
stop_all() {  # SIGTERM to everything still running, SIGKILL after 10 s, then clean /dev/shm.
  local signal_status=$1
  stopping=1
  trap '' INT TERM
  for pid in "${pids[@]}" $viewer_pid; do kill -TERM "$pid" 2>/dev/null; done
  local waited=0
  while [ $waited -lt 100 ]; do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1; waited=$((waited + 1))
  done
  for pid in "${pids[@]}" $viewer_pid; do kill -KILL "$pid" 2>/dev/null; done
  wait 2>/dev/null
  fastdds shm clean >/dev/null 2>&1
  echo "launch-local: stopped; logs in $out" >&2
  exit "$signal_status"
}
trap 'stop_all 130' INT
trap 'stop_all 143' TERM

coordinator_flags=()
[ "$coordinator" -eq 1 ] || coordinator_flags=(--no-coordinator)
if [ "$standby" -eq 1 ]; then
  if [ "$kind" != geolocation ] || [ "$coordinator" -eq 0 ]; then
    echo "launch-local: --standby needs a geolocation mission with its coordinator" >&2
    exit 2
  fi
  coordinator_flags+=(--expect-standby)
fi
if [ "$view" -eq 1 ]; then
  if [ "$kind" != geolocation ]; then
    echo "launch-local: --view shows geolocation missions only; $name is $kind" >&2
    exit 2
  fi
  if [ -n "$secure" ]; then
    echo "launch-local: --view with --secure: the viewer has no DDS-Security identity (docs/viewer.md)" >&2
    exit 2
  fi
  [ -x "$bin/igmpc-viewer" ] || { echo "launch-local: $bin/igmpc-viewer missing: build first" >&2; exit 2; }
  "${core_prefix[@]}" "$bin/igmpc-viewer" "${common[@]}" --port "$view_port" --exit-when-done \
    --announce >"$out/viewer.log" 2>&1 &
  viewer_pid=$!
  url=""
  for _ in $(seq 1 100); do  # its first line, once it listens
    url=$(grep -o -m 1 'http://[^ ]*' "$out/viewer.log" 2>/dev/null) && break
    kill -0 "$viewer_pid" 2>/dev/null || break
    sleep 0.1
  done
  if [ -z "$url" ]; then
    echo "launch-local: the viewer did not start (see $out/viewer.log)" >&2
    stop_all 1
  fi
  echo "launch-local: viewer at $url" >&2
  simulator_args=(--wait-for-viewer "${simulator_args[@]}")
fi
start_process simulator "${core_prefix[@]}" "$bin/igmpc-simulator" "${common[@]}" \
  "${coordinator_flags[@]}" "${simulator_args[@]}"
if [ "$kind" = geolocation ] && [ "$coordinator" -eq 1 ]; then
  start_process coordinator "${coordinator_prefix[@]}" "$bin/igmpc-coordinator" "${common[@]}" \
    "${coordinator_args[@]}"
  if [ "$standby" -eq 1 ]; then  # its own --out: its journal, report and record
    mkdir -p "$out/standby"
    standby_common=("${common[@]}")
    for i in "${!standby_common[@]}"; do
      [ "${standby_common[$i]}" != --out ] || standby_common[$((i + 1))]="$out/standby"
    done
    start_process standby "${standby_prefix[@]}" "$bin/igmpc-coordinator" \
      "${standby_common[@]}" "${coordinator_args[@]}" --standby
  fi
  # Real time: the coordinator's line per step (step, objective, fallbacks, late plans) on the
  # terminal as it comes, rather than silence until the end. tail ends with the coordinator.
  if [ "$mode" = realtime ] && [ "$quiet" -eq 0 ] && ! is_external coordinator; then
    tail -n +1 -s 0.5 -f --pid="${pids[-1]}" "$out/coordinator.log" 2>/dev/null |
      grep --line-buffered -E 'coordinator: step [0-9]+ of [0-9]+:' >&2 &
    progress_pid=$!
  fi
fi
for robot in $robots; do
  prefix=("${agent_prefix[@]}")
  [ -z "${agent_netns_of[$robot]:-}" ] || prefix=(ip netns exec "${agent_netns_of[$robot]}")
  start_process "agent-$robot" "${prefix[@]}" "$bin/igmpc-agent" "${common[@]}" \
    --robot "$robot" "${agent_args[@]}"
done
{
  echo "scenario $scenario"
  echo "mission $kind"
  echo "robots $robots"
  echo "mode $mode"
  echo "domain $domain"
  echo "run_id $run_id"
  echo "network $network"
  echo "secure ${secure:-no}"
  echo "overrides ${overrides[*]}"
  echo "external ${external[*]}"
} >"$out/launch.txt"
[ "$quiet" -eq 1 ] || echo "launch-local: $kind mission '$name' ($mode, domain $domain): ${names[*]} -> $out" >&2

# Wait for every process (or the timeout). `wait` returns early when a trapped signal arrives.
started=$SECONDS
statuses=()
for i in "${!pids[@]}"; do statuses[$i]=""; done
while :; do
  running=0
  for i in "${!pids[@]}"; do
    [ -n "${statuses[$i]}" ] && continue
    if kill -0 "${pids[$i]}" 2>/dev/null; then
      running=1
    else
      wait "${pids[$i]}"; statuses[$i]=$?
    fi
  done
  [ $running -eq 0 ] && break
  if [ -n "$timeout" ] && [ $((SECONDS - started)) -ge "$timeout" ]; then
    echo "launch-local: --timeout $timeout s reached" >&2
    stop_all 124
  fi
  sleep 0.2
done
trap - INT TERM
[ -z "$progress_pid" ] || wait "$progress_pid" 2>/dev/null
if [ -n "$viewer_pid" ]; then  # it ends by itself after the last step; not if the mission failed
  for _ in $(seq 1 30); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
  kill -TERM "$viewer_pid" 2>/dev/null
  wait "$viewer_pid" 2>/dev/null
fi
fastdds shm clean >/dev/null 2>&1

# With a standby: the mission's record is the coordinator's when it is whole (every step
# planned and recorded, not interrupted), else the standby's when that one is.
record_is_whole() {
  [ -f "$1" ] && ! grep -q -E '"(unplanned_steps|missing_steps)": *\[ *[0-9]|"interrupted": *true' "$1"
}
if [ "$standby" -eq 1 ] && ! record_is_whole "$out/run.json" &&
   record_is_whole "$out/standby/run.json"; then
  [ ! -f "$out/run.json" ] || mv "$out/run.json" "$out/run-primary.json"
  cp "$out/standby/run.json" "$out/run.json"
  echo "launch-local: run.json is the standby coordinator's (the coordinator's record is missing or not whole)" >&2
fi

# Every run directory with a record ends with its figures and report.html (as `igmpc report`;
# a record with missing steps, after a restart without the journal, is reported with its gaps
# marked). The report is an extra: if it fails, the launch says so and its status stays the
# mission's.
if [ -f "$out/run.json" ] && [ -x "$bin/igmpc" ]; then
  "$bin/igmpc" report --allow-gaps "$out/run.json" --out "$out" >"$out/report.log" 2>&1 ||
    echo "launch-local: igmpc report failed, no report.html (see $out/report.log)" >&2
fi

# A number from a JSON file written by the runtimes: json_number FILE KEY.
json_number() {
  grep -o "\"$2\": *[-0-9.eE+]*" "$1" 2>/dev/null | head -n 1 | sed 's/.*: *//'
}

failed=0
for i in "${!pids[@]}"; do [ "${statuses[$i]}" = 0 ] || failed=1; done
if [ "$quiet" -eq 0 ]; then
  printf '%-14s %-6s %s\n' process exit summary
  for i in "${!pids[@]}"; do
    process=${names[$i]}
    summary=""
    case "$process" in
      simulator)
        summary="steps $(json_number "$out/simulator.json" steps_done), missing commands $(json_number "$out/simulator.json" missing_commands), fallback commands $(json_number "$out/simulator.json" fallback_commands)" ;;
      coordinator)
        summary="steps fused $(json_number "$out/coordinator.json" steps_fused), invalid samples $(json_number "$out/coordinator.json" invalid_samples), duplicates $(json_number "$out/coordinator.json" duplicates), gaps $(json_number "$out/coordinator.json" gaps)" ;;
      standby)
        summary="steps fused $(json_number "$out/standby/coordinator.json" steps_fused), invalid samples $(json_number "$out/standby/coordinator.json" invalid_samples), duplicates $(json_number "$out/standby/coordinator.json" duplicates), gaps $(json_number "$out/standby/coordinator.json" gaps)" ;;
      agent-*)
        summary="steps $(json_number "$out/$process.json" steps_done), fallback steps $(json_number "$out/$process.json" fallback_steps)" ;;
    esac
    printf '%-14s %-6s %s\n' "$process" "${statuses[$i]}" "$summary"
  done
  if [ -f "$out/run.json" ]; then
    echo "final objective: $(grep -o '"final_objective_name": *"[^"]*"' "$out/run.json" | sed 's/.*: *//') = $(json_number "$out/run.json" final_objective_value)"
    echo "run record: $out/run.json"
    [ -f "$out/report.html" ] && echo "report: $out/report.html"
  fi
  echo "logs: $out"
fi
exit $failed
