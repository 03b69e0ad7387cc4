#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Configures the source tree with every optional dependency hidden (CMAKE_DISABLE_FIND_PACKAGE_*),
# as on a machine with Eigen alone: the configure must succeed, say once per part that it is off
# and why, and generate the core but none of the optional layers. The same configure with
# IGMPC_REQUIRE_ALL_PARTS=ON must fail.
# Usage: parts_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail
source=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "parts_test: FAIL: $*" >&2; exit 1; }
hidden=()
for package in Protobuf PkgConfig fastrtps fastcdr spdlog CLI11 nlohmann_json GTest benchmark Boost; do
  hidden+=("-DCMAKE_DISABLE_FIND_PACKAGE_$package=ON")
done
log=$work/configure.log
cmake -S "$source" -B "$work/eigen-only" -G Ninja -DCMAKE_BUILD_TYPE=Release "${hidden[@]}" \
  >"$log" 2>&1 || { cat "$log" >&2; fail "the configure with Eigen alone failed"; }
# CMake wraps warnings: compare the text as one line.
text=$(tr '\n' ' ' <"$log" | tr -s ' ')
for part in IGMPC_BUILD_SCENARIO IGMPC_BUILD_REFINER IGMPC_BUILD_RUNTIME IGMPC_BUILD_VIEWER \
            IGMPC_BUILD_TESTS IGMPC_BUILD_BENCH; do
  count=$(grep -o "igmpc: $part is OFF: " <<<"$text" | wc -l)
  [ "$count" = 1 ] || { cat "$log" >&2; fail "$count messages for $part, not one"; }
done
grep -q "igmpc: IGMPC_BUILD_SCENARIO is OFF: not found: Protobuf (Debian: libprotobuf-dev protobuf-compiler)" <<<"$text" ||
  fail "scenario message"
grep -q "igmpc: IGMPC_BUILD_REFINER is OFF: not found: Ipopt, spdlog (Debian: coinor-libipopt-dev" <<<"$text" ||
  fail "refiner message"
grep -q "igmpc: IGMPC_BUILD_RUNTIME is OFF: not found: fastrtps, fastcdr, nlohmann_json, CLI11, spdlog, the scenario part (IGMPC_BUILD_SCENARIO) (Debian: libfastrtps-dev" <<<"$text" ||
  fail "runtime message"
grep -q "igmpc: IGMPC_BUILD_VIEWER is OFF: not found: Boost, the runtime part (IGMPC_BUILD_RUNTIME) (Debian: libboost-dev)" <<<"$text" ||
  fail "viewer message"
grep -q -- "-- igmpc 0.2.0: building core, report$" "$log" || { cat "$log" >&2; fail "parts summary"; }
targets=$(ninja -C "$work/eigen-only" -t targets all)
for target in libigmpc_core.a libigmpc_report.a; do
  grep -q "$target" <<<"$targets" || fail "the core-only configure has no $target"
done
for target in libigmpc_scenario.a libigmpc_refine.a libigmpc_dds.a libigmpc_logging.a bin/igmpc; do
  if grep -q "$target" <<<"$targets"; then fail "the core-only configure builds $target"; fi
done
grep -q 'set(_igmpc_installed core;report)' "$work/eigen-only/igmpcConfig.cmake" ||
  fail "the core-only package does not list exactly core and report"
# The core's compile lines name Eigen and nothing else from outside.
commands=$(ninja -C "$work/eigen-only" -t commands libigmpc_core.a)
grep -q 'eigen3' <<<"$commands" || fail "the core's compile lines do not name Eigen"
if grep -E 'fastdds|fastrtps|protobuf|coin|spdlog' <<<"$commands"; then
  fail "the core compiles with an optional dependency (above)"
fi

if cmake -S "$source" -B "$work/required" -G Ninja "${hidden[@]}" -DIGMPC_REQUIRE_ALL_PARTS=ON \
     >"$work/required.log" 2>&1; then
  fail "IGMPC_REQUIRE_ALL_PARTS=ON configured without the optional dependencies"
fi
grep -q "igmpc: IGMPC_BUILD_SCENARIO cannot be built: not found: Protobuf" \
     <<<"$(tr '\n' ' ' <"$work/required.log" | tr -s ' ')" ||
  { cat "$work/required.log" >&2; fail "IGMPC_REQUIRE_ALL_PARTS failed without naming the part"; }
echo "parts_test: Eigen alone configures the core and report; each missing part said once"
