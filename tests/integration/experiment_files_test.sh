#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# What `igmpc experiment` does with its output directory when the file system or another process
# gets in the way (docs/reliability.md, "Experiment files"). Each CASE is one ctest test:
#   full-disk   a real full file system (a small tmpfs) stops the run with exit 1 and a clear
#               error; results.csv ends with a whole row, holds exactly the trials logged as
#               done, and after space is freed the same command finishes with every trial once.
#   read-only   resuming into a read-only file system exits 1 with one line naming the failure,
#               and changes nothing.
#   damaged     a results.csv cut by hand (after a comma, mid-number) resumes: the damaged last
#               row is named by its line, kept in results.csv.damaged and its trial rerun; a
#               damaged row before the last, or a trial twice, is refused and nothing changes.
#   lock        a second experiment on the same --out is refused while the first runs.
# The file-system cases mount a tmpfs in a mount namespace of their own (unshare), so nothing is
# left mounted whatever happens. Where mounting is not allowed (no CAP_SYS_ADMIN, e.g. an
# unprivileged container), full-disk limits the file size instead (RLIMIT_FSIZE: writes then fail
# with EFBIG just as they fail with ENOSPC) and read-only runs igmpc as user nobody on a
# directory without write permission; the log says which was used. IGMPC_TEST_NO_MOUNT=1 takes
# those fallbacks on any machine, to try them.
# Usage: experiment_files_test.sh IGMPC SOURCE_DIR CASE
set -euo pipefail
igmpc=$1
source_dir=$2
case_name=$3
cd "$source_dir"
fail() { echo "FAIL: $*" >&2; exit 1; }

# Re-run inside a private mount namespace when mounting is possible there.
if [ "${IGMPC_TEST_IN_NAMESPACE:-}" != 1 ] && [ "${IGMPC_TEST_NO_MOUNT:-}" != 1 ] &&
   [ "$case_name" != damaged ] &&
   [ "$case_name" != lock ] && unshare --mount --propagation private true 2>/dev/null; then
  IGMPC_TEST_IN_NAMESPACE=1 exec unshare --mount --propagation private "$0" "$@"
fi

work=$(mktemp -d /tmp/igmpc-experiment-files.XXXXXX)
chmod 755 "$work"
trap 'umount "$work/mnt" 2>/dev/null || true; rm -rf "$work"' EXIT
mkdir "$work/mnt"
can_mount=0
size=16m                                 # room for a whole experiment's files
[ "$case_name" = full-disk ] && size=64k  # a few pages: full after a few rows
if [ "${IGMPC_TEST_IN_NAMESPACE:-}" = 1 ] && mount -t tmpfs -o size=$size tmpfs "$work/mnt" 2>/dev/null; then
  can_mount=1
fi

# A tiny Table 2: 3 variants (fixed, greedy, N = 2) x TRIALS trials of 2 steps.
experiment() {  # experiment OUT TRIALS [extra flags]
  local out=$1 trials=$2; shift 2
  "$igmpc" experiment table2 --trials "$trials" --steps 2 --horizons 2 --jobs 2 --out "$out" "$@"
}
# Rows with a whole line of 14 cells; the rest is what is wrong.
check_rows() {  # check_rows CSV EXPECTED_ROWS
  awk -F, 'NR > 1 && NF != 14 {print FILENAME ":" NR ": " NF " cells"; bad = 1} END {exit bad}' "$1" \
    || fail "$1 has a damaged row"
  [ -z "$(tail -c 1 "$1")" ] || fail "$1 does not end with a newline"
  local rows=$(($(wc -l <"$1") - 1))
  [ "$rows" -eq "$2" ] || fail "$1: $rows rows, expected $2"
  [ "$(tail -n +2 "$1" | cut -d, -f1-4 | sort | uniq -d | wc -l)" -eq 0 ] || fail "$1: a trial twice"
}
# The trials' numbers without the timing columns, sorted: equal for the same trials.
numbers() { tail -n +2 "$1" | cut -d, -f1-8 | sort; }

case "$case_name" in
full-disk)
  # 40 trials per variant, of which those below 20 are already in results.csv (trial 0, which
  # writes a run record, among them): 60 rows remain for a full disk to refuse.
  experiment "$work/reference" 40 >"$work/reference.log" 2>&1 || { cat "$work/reference.log"; fail "reference run"; }
  out="$work/mnt/t2"
  if [ "$can_mount" = 1 ]; then
    echo "full-disk: a 64 KiB tmpfs filled to the last page"
    mkdir "$out"
    cp "$work/reference/settings.txt" "$out/"
    awk -F, 'NR == 1 || $3 < 20' "$work/reference/results.csv" >"$out/results.csv"
    dd if=/dev/zero of="$work/mnt/filler" bs=4096 >/dev/null 2>&1 || true
    status=0
    experiment "$out" 40 >"$work/full.log" 2>&1 || status=$?
  else
    echo "full-disk: cannot mount here; results.csv limited by RLIMIT_FSIZE instead"
    out="$work/t2"
    mkdir "$out"
    cp "$work/reference/settings.txt" "$out/"
    awk -F, 'NR == 1 || $3 < 20' "$work/reference/results.csv" >"$out/results.csv"
    limit=$((($(wc -c <"$out/results.csv") + 1500) / 1024))
    status=0
    (trap '' XFSZ; ulimit -f "$limit"; experiment "$out" 40) >"$work/full.log" 2>&1 || status=$?
  fi
  [ "$status" -eq 1 ] || { cat "$work/full.log"; fail "a full disk: exit $status, expected 1"; }
  grep -qE "results.csv: cannot append a row: (No space left on device|File too large)" "$work/full.log" \
    || { cat "$work/full.log"; fail "a full disk: no clear error"; }
  done_logged=$(grep -cE "trials [0-9]+/120 \(" "$work/full.log" || true)
  [ "$done_logged" -ge 1 ] && [ "$done_logged" -lt 60 ] \
    || { cat "$work/full.log"; fail "a full disk: $done_logged trials logged done, expected 1-59"; }
  # Exactly the trials logged as done reached the file, each whole.
  check_rows "$out/results.csv" $((60 + done_logged))
  # Space freed (or the limit gone): the same command finishes. The tmpfs grows to the size the
  # other cases use, since every trial's top view (trials/) needs more than its 64 KiB.
  rm -f "$work/mnt/filler"
  [ "$can_mount" = 1 ] && mount -o remount,size=16m "$work/mnt"
  experiment "$out" 40 >"$work/resume.log" 2>&1 || { cat "$work/resume.log"; fail "resume after freeing space"; }
  grep -q "$((60 + done_logged)) of 120 trials already in" "$work/resume.log" \
    || { cat "$work/resume.log"; fail "the resume did not reuse the rows written"; }
  check_rows "$out/results.csv" 120
  [ "$(numbers "$out/results.csv")" = "$(numbers "$work/reference/results.csv")" ] \
    || fail "the resumed experiment's numbers differ from an uninterrupted run's"
  ;;
read-only)
  out="$work/mnt/t2"
  [ "$can_mount" = 1 ] || out="$work/t2"
  experiment "$out" 2 >"$work/first.log" 2>&1 || { cat "$work/first.log"; fail "first run"; }
  cp -a "$out" "$work/before"
  status=0
  if [ "$can_mount" = 1 ]; then
    echo "read-only: the tmpfs remounted read-only"
    mount -o remount,ro "$work/mnt"
    experiment "$out" 3 >"$work/resume.log" 2>&1 || status=$?
    expected="Read-only file system"
  else
    echo "read-only: cannot mount here; igmpc runs as nobody on a directory it may not write"
    chmod -R a-w "$out"
    setpriv --reuid=65534 --regid=65534 --clear-groups "$igmpc" experiment table2 --trials 3 \
      --steps 2 --horizons 2 --jobs 2 --out "$out" >"$work/resume.log" 2>&1 || status=$?
    expected="Permission denied"
  fi
  [ "$status" -eq 1 ] || { cat "$work/resume.log"; fail "read-only: exit $status, expected 1"; }
  [ "$(wc -l <"$work/resume.log")" -eq 1 ] && grep -q "$expected" "$work/resume.log" \
    || { cat "$work/resume.log"; fail "read-only: not one line saying what failed"; }
  diff -r "$work/before" "$out" >/dev/null || fail "read-only: the directory changed"
  ;;
damaged)
  out="$work/t2"
  experiment "$out" 2 >"$work/first.log" 2>&1 || { cat "$work/first.log"; fail "first run"; }
  cp "$out/results.csv" "$work/complete.csv"
  # Cut after a comma, then mid-number: each time the last row is set aside and rerun.
  last=$(tail -n 1 "$work/complete.csv")
  for cut in "$(echo "$last" | cut -d, -f1-5)," "$(echo "$last" | cut -d, -f1-5 | head -c -3)"; do
    { head -n -1 "$work/complete.csv"; printf '%s' "$cut"; } >"$out/results.csv"
    rm -f "$out/results.csv.damaged"
    experiment "$out" 2 >"$work/resume.log" 2>&1 || { cat "$work/resume.log"; fail "resume after a cut: $cut"; }
    grep -q "results.csv:7: damaged last row (no end of line (cut short)) moved to .*results.csv.damaged; its trial runs again" \
      "$work/resume.log" || { cat "$work/resume.log"; fail "the cut row was not named"; }
    grep -q "5 of 6 trials already in" "$work/resume.log" || { cat "$work/resume.log"; fail "not resumed"; }
    [ "$(cat "$out/results.csv.damaged")" = "$cut" ] || fail "results.csv.damaged does not hold the cut row"
    check_rows "$out/results.csv" 6
    [ "$(numbers "$out/results.csv")" = "$(numbers "$work/complete.csv")" ] || fail "the rerun trial differs"
  done
  # A row with an empty number and its newline (an edit, not a cut) is damaged too.
  { head -n -1 "$work/complete.csv"; echo "$(echo "$last" | cut -d, -f1-13),"; } >"$out/results.csv"
  experiment "$out" 2 >"$work/resume.log" 2>&1 || { cat "$work/resume.log"; fail "resume after an empty cell"; }
  grep -q "results.csv:7: damaged last row (area_violation_steps '' is not a number)" "$work/resume.log" \
    || { cat "$work/resume.log"; fail "the empty cell was not named"; }
  check_rows "$out/results.csv" 6
  # Before the last row a damaged row (two glued together) or a repeated trial is refused.
  glued="$(sed -n 2p "$work/complete.csv" | cut -d, -f1-6)$(sed -n 3p "$work/complete.csv")"
  { head -n 1 "$work/complete.csv"; echo "$glued"; tail -n +4 "$work/complete.csv"; } >"$out/results.csv"
  cp "$out/results.csv" "$work/glued.csv"
  status=0
  experiment "$out" 2 >"$work/glued.log" 2>&1 || status=$?
  [ "$status" -eq 1 ] && grep -q "results.csv:2: damaged row (19 cells, expected 14) before the last row" "$work/glued.log" \
    && cmp -s "$out/results.csv" "$work/glued.csv" || { cat "$work/glued.log"; fail "a glued row was not refused"; }
  { cat "$work/complete.csv"; sed -n 3p "$work/complete.csv"; } >"$out/results.csv"
  status=0
  experiment "$out" 2 >"$work/twice.log" 2>&1 || status=$?
  [ "$status" -eq 1 ] && grep -q "results.csv:8: the trial of this row is also at line 3" "$work/twice.log" \
    || { cat "$work/twice.log"; fail "a trial twice was not refused"; }
  ;;
lock)
  # Held by another process (flock(1) on the same file): refused at once, nothing written.
  out="$work/t2"
  mkdir "$out"
  exec 9>"$out/experiment.lock"
  flock -n 9 || fail "cannot take the lock for the test"
  status=0
  experiment "$out" 2 >"$work/second.log" 2>&1 || status=$?
  [ "$status" -eq 1 ] && grep -q "another igmpc experiment is writing into this directory" "$work/second.log" \
    || { cat "$work/second.log"; fail "a held lock did not refuse the experiment"; }
  [ "$(ls "$out")" = "experiment.lock" ] || fail "the refused experiment wrote into the directory"
  exec 9>&-
  # Held by a running igmpc experiment (300 trials of 20 steps on one thread, some seconds): the
  # second is refused naming the first's pid, and the first runs on.
  "$igmpc" experiment table2 --trials 100 --steps 20 --horizons 2 --jobs 1 --out "$work/long" \
    >"$work/long.log" 2>&1 &
  first=$!
  for _ in $(seq 100); do [ -s "$work/long/results.csv" ] && break; sleep 0.05; done
  status=0
  "$igmpc" experiment table2 --trials 100 --steps 20 --horizons 2 --jobs 1 --out "$work/long" \
    >"$work/race.log" 2>&1 || status=$?
  kill -0 "$first" 2>/dev/null || { cat "$work/long.log"; fail "the first experiment ended too early for the test"; }
  kill "$first"
  wait "$first" 2>/dev/null || true
  [ "$status" -eq 1 ] && grep -q "another igmpc experiment (pid $first) is writing into this directory" "$work/race.log" \
    || { cat "$work/race.log"; fail "a running experiment did not refuse the second"; }
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
echo "experiment files ($case_name): passed"
