#!/usr/bin/env bash
# The whole test suite from a clean clone, in two builds:
#   1. build/ (Release): every test that starts processes or a browser, through ctest:
#      integration, runtime, system, fault, DDS-Security and report-rendering tests, the igmpc
#      CLI checks, side by side except the few that need the machine alone (RUN_SERIAL, listed in
#      tests/system/CMakeLists.txt). The unit tests are not built here (IGMPC_UNIT_TESTS=OFF) ...
#   2. ... they run in build-sanitize/ under AddressSanitizer and UndefinedBehaviorSanitizer with
#      the runtime tests (the nodes and the Fast DDS adapter in one process), the fuzz targets'
#      seeds and regressions, then each fuzz target for $IGMPC_FUZZ_SECONDS (default 30) s:
#      deploy/sanitize.sh --scope in-process.
# Both stages run even if the first fails; the exit status is 0 only if both pass.
# Usage: deploy/test.sh [extra ctest arguments for stage 1]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/deploy/bootstrap.sh"
jobs=$(nproc)
start=$(date +%s)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DIGMPC_UNIT_TESTS=OFF \
  >build-configure.log 2>&1 || { cat build-configure.log >&2; exit 1; }
cmake --build build --parallel "$jobs"
echo "test: build/ took $(($(date +%s) - start)) s"
failed=()
ctest --test-dir build --output-on-failure --parallel "$jobs" --timeout 900 "$@" ||
  failed+=("process-level tests (build/)")

start=$(date +%s)
"$root/deploy/sanitize.sh" --scope in-process --fuzz-seconds "${IGMPC_FUZZ_SECONDS:-30}" ||
  failed+=("sanitized in-process tests and fuzzing (build-sanitize/)")
echo "test: sanitized stage took $(($(date +%s) - start)) s"

if [ ${#failed[@]} -gt 0 ]; then
  printf 'test: FAILED: %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "test: all passed"
