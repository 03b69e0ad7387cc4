#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The whole test suite from a clean clone, in two builds (both unity builds: a target's sources
# are compiled a few to a translation unit, about a third quicker):
#   1. build/ (Release): every test that starts processes or a browser, through ctest:
#      integration, runtime, system, fault, DDS-Security and report-rendering tests, the igmpc
#      CLI checks, side by side except the few that need the machine alone (RUN_SERIAL, listed in
#      tests/system/CMakeLists.txt). The unit tests are not built here (IGMPC_UNIT_TESTS=OFF) ...
#   2. ... they run in build-sanitize/ under AddressSanitizer and UndefinedBehaviorSanitizer with
#      every other test but the fault tests: the runtime, system, DDS-Security, integration and
#      report-rendering tests, the fuzz targets' seeds and regressions, then each fuzz target for
#      $IGMPC_FUZZ_SECONDS (default 30) s: deploy/sanitize.sh -- -LE '^fault$'. The fault tests
#      kill, hang and cut processes for set lengths of real time, calibrated for Release; they run
#      sanitized with deploy/sanitize.sh alone (about 12 minutes, docs/reliability.md).
# Both stages run even if the first fails; the exit status is 0 only if both pass.
# Usage: deploy/test.sh [extra ctest arguments for stage 1]
set -euo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/deploy/bootstrap.sh"
jobs=$(nproc)
start=$(date +%s)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DIGMPC_UNIT_TESTS=OFF -DIGMPC_REQUIRE_ALL_PARTS=ON \
  -DCMAKE_UNITY_BUILD=ON >build-configure.log 2>&1 || { cat build-configure.log >&2; exit 1; }
cmake --build build --parallel "$jobs"
echo "test: build/ took $(($(date +%s) - start)) s"
failed=()
ctest --test-dir build --output-on-failure --parallel "$jobs" --timeout 900 "$@" ||
  failed+=("process-level tests (build/)")

start=$(date +%s)
"$root/deploy/sanitize.sh" --fuzz-seconds "${IGMPC_FUZZ_SECONDS:-30}" -- -LE '^fault$' ||
  failed+=("sanitized tests and fuzzing (build-sanitize/)")
echo "test: sanitized stage took $(($(date +%s) - start)) s"

if [ ${#failed[@]} -gt 0 ]; then
  printf 'test: FAILED: %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "test: all passed"
