#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The suite under AddressSanitizer and UndefinedBehaviorSanitizer, then every libFuzzer target for
# a bounded time (issue 7, "Bad input"; the targets are described in tests/fuzz/CMakeLists.txt).
#
#   1. deploy/bootstrap.sh (installs clang and libclang-rt-14-dev with the other packages);
#   2. configures BUILD_DIR (default build-sanitize/) with clang++, IGMPC_SANITIZE=ON,
#      IGMPC_FUZZ=ON, -O1 -gline-tables-only with assertions on, as a unity build, and builds it
#      (--scope in-process: only the test executables whose tests run in one process, and the
#      fuzz targets);
#   3. ctest: every test (unit, integration, runtime, system, fault, security), and each fuzz
#      target over its seeds and regression inputs (--scope in-process: ctest -L
#      'unit|runtime|fuzz');
#   4. each fuzz target for --fuzz-seconds from its seed corpus and BUILD_DIR/fuzz/corpus/<target>
#      (kept between runs, so later runs start where earlier ones stopped), printing executions.
#
# Fails (exit 1) when a test fails, when a sanitizer reports anything, also from a child process
# whose exit status a test ignores (reports go to BUILD_DIR/sanitizer-logs/ and are printed), or
# when a fuzz target finds an input that crashes, hangs, leaks or breaks its oracle (the input is
# kept in BUILD_DIR/fuzz/findings/<target>/; rerun it with `BUILD_DIR/bin/<target> FILE`).
# Every step runs even after an earlier one failed, so one run lists every finding.
set -euo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
  cat <<'EOF'
Usage: deploy/sanitize.sh [options] [-- extra ctest arguments]

Builds igmpc with AddressSanitizer + UndefinedBehaviorSanitizer (clang), runs the test suite,
then runs every libFuzzer target for a bounded time.

Options:
  --fuzz-seconds N   run each fuzz target for N seconds (default 60; 0 skips fuzzing)
  --jobs N           parallel build and test jobs (default: nproc)
  --build-dir DIR    build directory (default: build-sanitize, relative to the repository)
  --scope all|in-process
                     all (default): every target and every test (deploy/test.sh runs it with
                     -- -LE '^fault$');
                     in-process: the unit tests, the runtime tests (the nodes and the Fast DDS
                     adapter in one process) and the fuzz targets only, a quicker check
  --skip-tests       build, then only fuzz
  --help             this text

Extra ctest arguments select tests, for example -- -LE '^fault$' (every test but the fault
tests, what deploy/test.sh runs) or -- -L fault (only them: about 12 minutes on 2 cores).

Environment: ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS given by the caller are appended to
the script's own (later settings win). Suppressions: deploy/sanitizer/.
EOF
}

fuzz_seconds=60
jobs=$(nproc)
build_dir=build-sanitize
run_tests=1
scope=all
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --fuzz-seconds) fuzz_seconds=${2:?--fuzz-seconds needs a number}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    --build-dir) build_dir=${2:?--build-dir needs a directory}; shift 2 ;;
    --skip-tests) run_tests=0; shift ;;
    --scope) scope=${2:?--scope needs all or in-process}; shift 2 ;;
    --help|-h) usage; exit 0 ;;
    --) shift; ctest_args=("$@"); break ;;
    *) echo "sanitize: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$scope" in
  all) build_targets=(); test_selection=() ;;
  in-process)
    build_targets=(--target igmpc_in_process_tests)
    test_selection=(-L '^(unit|runtime|fuzz)$') ;;
  *) echo "sanitize: --scope is all or in-process, not '$scope'" >&2; exit 2 ;;
esac
for number in "$fuzz_seconds" "$jobs"; do
  [[ "$number" =~ ^[0-9]+$ ]] || { echo "sanitize: '$number' is not a number" >&2; exit 2; }
done
cd "$root"
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac

"$root/deploy/bootstrap.sh"

failures=()
seconds_since() { echo $(($(date +%s) - $1)); }

# --- configure and build ------------------------------------------------------------------------
start=$(date +%s)
mkdir -p "$build_dir"
# -O1 and line tables only: a third less compile time than -O2 -g, and enough for the reports'
# stacks. No NDEBUG: assertions (Eigen's dimension checks too) are part of what is checked.
# A unity build, as deploy/test.sh's Release build: each target's sources are compiled a few to a
# translation unit, so the standard library, Eigen and gtest are parsed and instantiated once per
# batch, not once per file.
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only" -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_CXX_COMPILER=clang++ -DIGMPC_SANITIZE=ON -DIGMPC_FUZZ=ON -DIGMPC_REQUIRE_ALL_PARTS=ON \
  >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log" >&2; exit 1; }
cmake --build "$build_dir" --parallel "$jobs" "${build_targets[@]}"
echo "sanitize: configure and build ($scope) took $(seconds_since "$start") s with $jobs jobs"

# --- sanitizer settings ---------------------------------------------------------------------------
supp="$root/deploy/sanitizer"
logs="$build_dir/sanitizer-logs"
# Reports of the test run go to files, one per process: a system test that ignores how a child
# process ended cannot lose one. UBSan prints no stack by default; halt so a report fails the test.
# deploy/sanitizer/asan.options: what the uninstrumented Debian libraries need, with reasons.
asan_for_libraries=$(grep -v -E '^\s*(#|$)' "$supp/asan.options" | paste -sd: -)
asan_common="detect_leaks=1:check_initialization_order=1:strict_init_order=1:$asan_for_libraries"
ubsan_common="print_stacktrace=1:halt_on_error=1"
# deploy/sanitizer/lsan.supp: leaks inside the uninstrumented Debian libraries, with reasons.
lsan_common="print_suppressions=0:suppressions=$supp/lsan.supp"
with_caller() { if [ -n "$2" ]; then echo "$1:$2"; else echo "$1"; fi; }

# --- tests ----------------------------------------------------------------------------------------
if [ "$run_tests" = 1 ]; then
  rm -rf "$logs"
  mkdir -p "$logs"
  start=$(date +%s)
  ctest_status=0
  ASAN_OPTIONS=$(with_caller "$asan_common:log_path=$logs/report" "${ASAN_OPTIONS:-}") \
  UBSAN_OPTIONS=$(with_caller "$ubsan_common:log_path=$logs/report" "${UBSAN_OPTIONS:-}") \
  LSAN_OPTIONS=$(with_caller "$lsan_common" "${LSAN_OPTIONS:-}") \
    ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" --timeout 900 \
      "${test_selection[@]}" "${ctest_args[@]}" || ctest_status=$?
  echo "sanitize: ctest took $(seconds_since "$start") s (exit status $ctest_status)"
  [ "$ctest_status" = 0 ] || failures+=("ctest")
  reports=$(find "$logs" -type f | sort)
  if [ -n "$reports" ]; then
    echo "sanitize: sanitizer reports from the test run:" >&2
    for report in $reports; do
      echo "=== $report" >&2
      cat "$report" >&2
    done
    failures+=("sanitizer reports in $logs")
  fi
fi

# --- fuzzing --------------------------------------------------------------------------------------
fuzz_targets=(scenario_loader_fuzzer dds_sample_fuzzer)
declare -A fuzz_seeds=(
  [scenario_loader_fuzzer]="$build_dir/tests/fuzz/seeds/scenario_loader"
  [dds_sample_fuzzer]="$build_dir/tests/fuzz/seeds/dds_sample")
declare -A fuzz_flags=(
  [scenario_loader_fuzzer]="-dict=$build_dir/tests/fuzz/scenario.dict"
  # The largest sample on the wire, a fused estimate of 256 targets, is about 27 KB.
  [dds_sample_fuzzer]="-max_len=32768")
summary=()
if [ "$fuzz_seconds" -gt 0 ]; then
  for target in "${fuzz_targets[@]}"; do
    corpus="$build_dir/fuzz/corpus/$target"
    findings="$build_dir/fuzz/findings/$target"
    log="$build_dir/fuzz/$target.log"
    mkdir -p "$corpus" "$findings"
    echo "sanitize: fuzzing $target for $fuzz_seconds s (log $log)"
    status=0
    # shellcheck disable=SC2086  # the flags are several words
    ASAN_OPTIONS=$(with_caller "$asan_common" "${ASAN_OPTIONS:-}") \
    UBSAN_OPTIONS=$(with_caller "$ubsan_common" "${UBSAN_OPTIONS:-}") \
    LSAN_OPTIONS=$(with_caller "$lsan_common" "${LSAN_OPTIONS:-}") \
      "$build_dir/bin/$target" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$findings/" ${fuzz_flags[$target]} \
        "$corpus" "${fuzz_seeds[$target]}" >"$log" 2>&1 || status=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
    if [ "$status" = 0 ]; then
      result="clean"
    else
      result="FINDING (exit $status)"
      failures+=("$target")
      echo "sanitize: $target found an input it fails on; the end of its log:" >&2
      grep -v -E '^#[0-9]+\s+(NEW|REDUCE|pulse)|NEW_FUNC' "$log" | tail -n 60 >&2
      echo "sanitize: kept in $findings/; rerun with: $build_dir/bin/$target FILE" >&2
    fi
    summary+=("$(printf '%-24s %9s executions %7s exec/s  %s' "$target" "${runs:-?}" \
                 "${rate:-?}" "$result")")
  done
  echo "sanitize: fuzzing, $fuzz_seconds s per target:"
  printf '  %s\n' "${summary[@]}"
fi

if [ ${#failures[@]} -gt 0 ]; then
  echo "sanitize: FAILED: ${failures[*]}" >&2
  exit 1
fi
echo "sanitize: clean"
