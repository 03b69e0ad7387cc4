#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `--version` on every binary and script: exit 0 and one line
#   NAME VERSION (commit COMMIT, clean|dirty tree, BUILD_TYPE build)
# with the project's version, the checkout's HEAD as COMMIT (the binaries are those of the last
# build: run after building, as ctest is), the tree state git reports now and, for the
# binaries, this build's type. Nothing else may happen (deploy/demo.sh would otherwise
# bootstrap and build).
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
  local expected="^$name $version \\(commit $commit, $tree tree, $type_pattern build\\)\$"
  grep -qE "$expected" <<<"$output" || fail "$name --version: '$output' does not match '$expected'"
  echo "$output"
}

for binary in "$@"; do
  check "$(basename "$binary")" "$build_type" "$binary"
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
