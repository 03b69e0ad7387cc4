#!/usr/bin/env bash
# The whole test suite from a clean clone: install packages, configure, build into build/, run
# every test through ctest (IGMPC_TEST_SECURITY=1 adds the DDS-Security tests).
# Usage: deploy/test.sh [extra ctest arguments]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/deploy/bootstrap.sh"
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >build-configure.log 2>&1 || {
  cat build-configure.log >&2; exit 1; }
cmake --build build --parallel "$jobs"
# The DDS-Security system tests are known to be flaky upstream (docs/security.md): they run
# only with IGMPC_TEST_SECURITY=1 (or `ctest --test-dir build -L security`).
exclude=(-LE security)
if [ "${IGMPC_TEST_SECURITY:-0}" = 1 ]; then exclude=(); fi
ctest --test-dir build --output-on-failure --parallel "$jobs" --timeout 900 "${exclude[@]}" "$@"
