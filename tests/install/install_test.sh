#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the build into an empty prefix, then configures, builds and runs against it, as
# another project would: examples/plan_one_step (the core alone), examples/run_scenario (a
# shipped scenario flown in one process) and tests/install/all_components (every component and
# its dependencies linked). Then runs the installed igmpc from a folder outside the repository:
# `igmpc experiment table2` and `igmpc bench --quick` must find the shipped scenarios.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }
run() {  # run LOG command...: the command's output goes to LOG, shown if it fails
  local log=$1; shift
  "$@" >"$log" 2>&1 || { cat "$log" >&2; fail "$* (exit $?)"; }
}

run "$work/install.log" cmake --install "$build" --prefix "$prefix"
libdir=$(cd "$prefix" && ls -d lib*/cmake/igmpc | head -1)
[ -n "$libdir" ] || fail "no lib*/cmake/igmpc in $prefix"
for file in bin/igmpc bin/igmpc-simulator bin/igmpc-agent bin/igmpc-coordinator \
            "$libdir/igmpcConfig.cmake" "$libdir/igmpcConfigVersion.cmake" \
            include/igmpc/version.h include/igmpc/planning/geolocation_planner.h \
            include/igmpc/scenario/scenario.h include/igmpc/runtime/transport.h \
            include/igmpc/nodes/agents/geolocation_agent_node.h \
            share/igmpc/scenarios/geolocation_paper.textproto share/igmpc/fastdds_profiles.xml \
            share/doc/igmpc/LICENSE; do
  [ -e "$prefix/$file" ] || fail "not installed: $file"
done
for component in core report logging scenario refine runtime dds nodes; do
  [ -f "$prefix/$libdir/igmpc-$component-targets.cmake" ] || fail "no export of $component"
done
# No installed header may pull in what the layers keep private.
if grep -rlE '#include [<"](fastdds/|fastrtps/|fastcdr/|Ip[A-Z][A-Za-z]*\.hpp|google/protobuf|[a-z_]+\.pb\.h|igmpc\.h"|igmpcPubSubTypes)' \
     "$prefix/include"; then
  fail "installed headers (above) include Fast DDS, Ipopt, Protobuf or generated code"
fi
# The core's exported interface is Eigen alone (the build-only warnings leave an empty
# $<LINK_ONLY:>, which links nothing).
core_links=$(sed -n 's/^ *INTERFACE_LINK_LIBRARIES "\(.*\)"$/\1/p' \
             "$prefix/$libdir/igmpc-core-targets.cmake" | sed 's/;[\\]*\$<LINK_ONLY:>//g')
[ "$core_links" = 'Eigen3::Eigen' ] || fail "igmpc::core links '$core_links', not Eigen3::Eigen alone"

build_example() {  # build_example NAME SOURCE: configure and build SOURCE against the prefix
  local name=$1 dir=$2
  run "$work/$name-configure.log" cmake -S "$dir" -B "$work/$name" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
  run "$work/$name-build.log" nice -n 19 cmake --build "$work/$name" -j 2
}
build_example plan_one_step "$source/examples/plan_one_step"
build_example run_scenario "$source/examples/run_scenario"
build_example all_components "$source/tests/install/all_components"
grep -q "igmpc 0.2.0 from $prefix" "$work/all_components-configure.log" ||
  fail "all_components did not find igmpc 0.2.0 in $prefix"

# What find_package(igmpc) accepts and refuses, in a throwaway project: REQUEST and COMPONENTS
# from the command line; it prints which igmpc:: targets exist.
probe=$work/probe
mkdir -p "$probe"
cat >"$probe/CMakeLists.txt" <<'PROBE'
cmake_minimum_required(VERSION 3.25)
project(igmpc_probe LANGUAGES CXX)
find_package(igmpc ${REQUEST} REQUIRED COMPONENTS ${COMPONENTS})
set(found "")
foreach(target core report logging scenario refine runtime dds dds_types nodes agent_node
               simulator_node coordinator_node)
  if(TARGET igmpc::${target})
    list(APPEND found igmpc::${target})
  endif()
endforeach()
message(STATUS "igmpc targets: ${found}")
PROBE
probe() {  # probe NAME REQUEST COMPONENTS [cmake args...]: configure the probe, log in NAME.log
  local name=$1 request=$2 components=$3
  shift 3
  rm -rf "$probe/$name"
  cmake -S "$probe" -B "$probe/$name" -DCMAKE_PREFIX_PATH="$prefix" -DREQUEST="$request" \
    "-DCOMPONENTS=$components" "$@" >"$work/probe-$name.log" 2>&1
}
# The core alone, with every other dependency hidden: Eigen is all it needs.
probe core 0.2 core -DCMAKE_DISABLE_FIND_PACKAGE_Protobuf=ON -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_fastrtps=ON -DCMAKE_DISABLE_FIND_PACKAGE_fastcdr=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_spdlog=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON ||
  { cat "$work/probe-core.log" >&2; fail "find_package(igmpc 0.2 COMPONENTS core) needs more than Eigen"; }
grep -q -- "-- igmpc targets: igmpc::core$" "$work/probe-core.log" ||
  { cat "$work/probe-core.log" >&2; fail "COMPONENTS core loaded more than igmpc::core"; }
# A component brings what it needs: scenario brings core and report.
probe scenario 0.2 scenario || { cat "$work/probe-scenario.log" >&2; fail "COMPONENTS scenario"; }
grep -q -- "-- igmpc targets: igmpc::core;igmpc::report;igmpc::scenario$" "$work/probe-scenario.log" ||
  { cat "$work/probe-scenario.log" >&2; fail "COMPONENTS scenario did not bring exactly core and report"; }
probe all 0.2 "" || { cat "$work/probe-all.log" >&2; fail "find_package(igmpc 0.2) with no components"; }
grep -q -- "-- igmpc targets: igmpc::core;igmpc::report;igmpc::logging;igmpc::scenario;igmpc::refine;igmpc::runtime;igmpc::dds;igmpc::dds_types;igmpc::nodes;igmpc::agent_node;igmpc::simulator_node;igmpc::coordinator_node$" \
  "$work/probe-all.log" || { cat "$work/probe-all.log" >&2; fail "no COMPONENTS did not load every component"; }
# Refused: another minor version, a later one, a component that does not exist.
for request in 0.1 0.3 1.0; do
  if probe "version-$request" "$request" core; then fail "find_package(igmpc $request) accepted 0.2.0"; fi
done
if probe nosuch 0.2 "core;nosuch"; then fail "find_package(igmpc COMPONENTS nosuch) succeeded"; fi
grep -q "igmpc has no component 'nosuch'" "$work/probe-nosuch.log" ||
  { cat "$work/probe-nosuch.log" >&2; fail "an unknown component was refused without naming it"; }

# Run from a folder that is neither the repository nor the prefix.
outside=$work/elsewhere
mkdir -p "$outside"
cd "$outside"
run "$work/plan_one_step.out" "$work/plan_one_step/plan_one_step"
grep -q '^status exact' "$work/plan_one_step.out" || fail "plan_one_step: $(cat "$work/plan_one_step.out")"
run "$work/run_scenario.out" "$work/run_scenario/run_scenario"
grep -q 'geolocation mission, 10 steps' "$work/run_scenario.out" ||
  fail "run_scenario: $(cat "$work/run_scenario.out")"
[ -s run.json ] || fail "run_scenario wrote no run.json"
run "$work/all_components.out" "$work/all_components/all_components"
grep -q 'version 0.2.0' "$work/all_components.out" || fail "all_components: $(cat "$work/all_components.out")"

# The installed command finds the shipped scenarios from here.
run "$work/experiment.log" "$prefix/bin/igmpc" experiment table2 --trials 1 --steps 3 \
  --horizons 2 --jobs 1 --out "$outside/table2"
[ -s "$outside/table2/results.csv" ] || fail "igmpc experiment table2 wrote no results.csv"
grep -q "$prefix/share/igmpc/scenarios/geolocation_paper.textproto" "$outside/table2/table.md" ||
  fail "igmpc experiment table2 did not use the installed scenario"
run "$work/robots.log" "$prefix/bin/igmpc-simulator" scenarios/geolocation_paper.textproto \
  --qos fastdds_profiles.xml --list-robots
[ "$(cat "$work/robots.log")" = "geolocation 0 1" ] ||
  fail "the installed igmpc-simulator with the shipped scenario and profiles: $(cat "$work/robots.log")"
run "$work/bench.log" "$prefix/bin/igmpc" bench --quick --out "$outside/bench"
[ -s "$outside/bench/bench.csv" ] || fail "igmpc bench --quick wrote no bench.csv"
echo "install_test: installed into $prefix; three consumer projects built and ran; the installed" \
     "igmpc ran experiment table2 and bench --quick from $outside"
