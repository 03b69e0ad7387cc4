#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The commands of a build tree find the shipped scenarios from a folder outside the repository:
# `igmpc run scenarios/...`, `igmpc experiment table2` and `igmpc bench --quick` with their
# default scenario paths, and `deploy/launch-local.sh scenarios/...`; IGMPC_DATA_DIR overrides
# where they are looked for; a missing file is still refused with exit 2 and its name.
# (install_test.sh checks the installed igmpc the same way.)
# Usage: shipped_files_test.sh IGMPC SOURCE_DIR WORK_DIR
set -euo pipefail
igmpc=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work/elsewhere"
cd "$work/elsewhere"
fail() { echo "shipped_files_test: FAIL: $*" >&2; exit 1; }
[ ! -e scenarios ] || fail "the test folder has a scenarios/ of its own"

"$igmpc" run scenarios/geolocation_paper.textproto --steps 2 --out run >run.log 2>&1 ||
  { cat run.log >&2; fail "igmpc run scenarios/geolocation_paper.textproto from $PWD"; }
[ -s run/run.json ] || fail "igmpc run wrote no run.json"
"$igmpc" experiment table2 --trials 1 --steps 3 --horizons 2 --jobs 1 --out table2 \
  >table2.log 2>&1 || { cat table2.log >&2; fail "igmpc experiment table2 from $PWD"; }
[ -s table2/results.csv ] || fail "igmpc experiment table2 wrote no results.csv"
"$igmpc" bench --quick --out bench >bench.log 2>&1 ||
  { cat bench.log >&2; fail "igmpc bench --quick from $PWD"; }
[ -s bench/bench.csv ] || fail "igmpc bench --quick wrote no bench.csv"

# The runtime binaries' SCENARIO and --qos: the shipped profiles by their file name.
"$(dirname "$igmpc")/igmpc-simulator" scenarios/geolocation_paper.textproto \
  --qos fastdds_profiles.xml --list-robots >robots.log 2>&1 ||
  { cat robots.log >&2; fail "igmpc-simulator scenarios/... --qos fastdds_profiles.xml from $PWD"; }
[ "$(cat robots.log)" = "geolocation 0 1" ] || fail "igmpc-simulator --list-robots: $(cat robots.log)"

# deploy/launch-local.sh too, with the same relative name (DDS domain 230: no other test's).
"$source/deploy/launch-local.sh" scenarios/geolocation_paper.textproto --steps 2 --domain 230 \
  --bin "$(dirname "$igmpc")" --out "$PWD/fleet" --quiet >fleet.log 2>&1 ||
  { cat fleet.log >&2; fail "deploy/launch-local.sh scenarios/geolocation_paper.textproto from $PWD"; }
[ -s fleet/run.json ] || fail "deploy/launch-local.sh wrote no run.json"

# IGMPC_DATA_DIR comes first: a folder with its own (renamed) paper scenario.
mkdir -p data/scenarios
sed 's/^name: .*/name: "from_data_dir"/' "$source/scenarios/geolocation_paper.textproto" \
  >data/scenarios/geolocation_paper.textproto
IGMPC_DATA_DIR=$PWD/data "$igmpc" run scenarios/geolocation_paper.textproto --steps 1 \
  --out from-data >from-data.log 2>&1 || { cat from-data.log >&2; fail "IGMPC_DATA_DIR run"; }
grep -q '"from_data_dir"' from-data/run.json || fail "IGMPC_DATA_DIR was not searched first"

# A file that exists nowhere is still the user's error.
set +e
"$igmpc" run scenarios/no_such_scenario.textproto --steps 1 >missing.log 2>&1
code=$?
set -e
[ "$code" = 2 ] || { cat missing.log >&2; fail "a missing scenario exited $code, not 2"; }
grep -q 'scenarios/no_such_scenario.textproto' missing.log || fail "the error does not name the file"
echo "shipped_files_test: run, experiment table2 and bench --quick found the shipped files from $PWD"
