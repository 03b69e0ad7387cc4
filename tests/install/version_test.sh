#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `--version` on every binary and script: exit 0 and one line
#   NAME VERSION (commit COMMIT, clean|dirty tree, BUILD_TYPE build)
# with the project's version and the checkout's HEAD as COMMIT (the binaries are those of the
# last build: run after building, as ctest is); the scripts' tree state is the one git reports
# now, the binaries' that of their build (clean or dirty), and the binaries' build type this
# build's. Nothing else may happen (deploy/demo.sh would otherwise bootstrap and build). Then
# cmake/igmpc_build_info.cmake, which fills the binaries' line, is run on a scratch git
# repository: a clean tree, an edited tracked file and a folder outside git must give
# "clean", "dirty" and "unknown".
# Usage: version_test.sh SOURCE_DIR VERSION BUILD_TYPE BINARY...
set -euo pipefail
source=$1 version=$2 build_type=$3
shift 3
fail() { echo "version_test: FAIL: $*" >&2; exit 1; }
commit=$(git -C "$source" rev-parse --verify HEAD)
if [ -z "$(git -C "$source" status --porcelain --untracked-files=no)" ]; then
  tree=clean
else
  tree=dirty
fi
[ -n "$build_type" ] || build_type=none

check() {  # check NAME TYPE_PATTERN COMMAND...: one --version line, exit 0
  local name=$1 type_pattern=$2
  shift 2
  local output code
  set +e
  output=$("$@" --version 2>&1)
  code=$?
  set -e
  [ "$code" = 0 ] || fail "$name --version exited $code: $output"
  [ "$(wc -l <<<"$output")" = 1 ] || fail "$name --version printed more than one line: $output"
  local expected="^$name $version \\(commit $commit, ${tree} tree, $type_pattern build\\)\$"
  grep -qE "$expected" <<<"$output" || fail "$name --version: '$output' does not match '$expected'"
  echo "$output"
}

binaries_tree='(clean|dirty)'
for binary in "$@"; do
  tree=$binaries_tree check "$(basename "$binary")" "$build_type" "$binary"
done
# The scripts report the build type of the source tree's build/ (or "unconfigured").
scripts=("$source"/deploy/*.sh "$source"/deploy/security/*.sh)
[ "${#scripts[@]}" -ge 8 ] || fail "only ${#scripts[@]} scripts found in deploy/"
for script in "${scripts[@]}"; do
  check "$(basename "$script")" '[A-Za-z]+' "$script"
done
for script in "$source"/docs/studies/*.py; do
  check "$(basename "$script")" '[A-Za-z]+' python3 "$script"
done

# The generator of the binaries' line, on a scratch repository.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
generate() {  # generate DIR: the commit and tree the build-info script writes for DIR
  cmake -DSOURCE_DIR="$1" -DOUTPUT="$scratch/out.cc" -DTEMPLATE="$source/cmake/build_info.cc.in" \
    -DVERSION=9.8.7 -DBUILD_TYPE=Debug -P "$source/cmake/igmpc_build_info.cmake" >/dev/null
  tr '\n' ' ' <"$scratch/out.cc" | tr -s ' ' | grep -o '"9.8.7", "[^"]*", "[^"]*", "Debug"'
}
mkdir -p "$scratch/repo" "$scratch/plain"
git -C "$scratch/repo" init -q
echo one >"$scratch/repo/file"
git -C "$scratch/repo" add file
git -C "$scratch/repo" -c user.name=test -c user.email=test@invalid commit -qm one
scratch_commit=$(git -C "$scratch/repo" rev-parse HEAD)
[ "$(generate "$scratch/repo")" = "\"9.8.7\", \"$scratch_commit\", \"clean\", \"Debug\"" ] ||
  fail "build info of a clean tree: $(generate "$scratch/repo")"
echo untracked >"$scratch/repo/other"  # untracked files do not make a tree dirty
[ "$(generate "$scratch/repo")" = "\"9.8.7\", \"$scratch_commit\", \"clean\", \"Debug\"" ] ||
  fail "build info with an untracked file: $(generate "$scratch/repo")"
echo two >"$scratch/repo/file"
[ "$(generate "$scratch/repo")" = "\"9.8.7\", \"$scratch_commit\", \"dirty\", \"Debug\"" ] ||
  fail "build info of an edited tree: $(generate "$scratch/repo")"
[ "$(generate "$scratch/plain")" = '"9.8.7", "unknown", "unknown", "Debug"' ] ||
  fail "build info outside git: $(generate "$scratch/plain")"
echo "version_test: every binary and script printed its line; the build info generator tells clean, dirty and unknown apart"
