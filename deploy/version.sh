#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Prints the `--version` line of the scripts, in the binaries' form:
#   NAME VERSION (commit COMMIT, clean|dirty|unknown tree, BUILD_TYPE build)
# VERSION is project(igmpc VERSION ...) of CMakeLists.txt, COMMIT and the tree state come from
# git (unknown outside a checkout), BUILD_TYPE is that of build/, the build the scripts run
# ("unconfigured" if there is none). Usage: deploy/version.sh [NAME]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
name=${1:-version.sh}
[ "$name" != --version ] || name=version.sh
version=$(sed -n 's/^project(igmpc VERSION \([0-9][0-9.]*\).*/\1/p' "$root/CMakeLists.txt")
commit=unknown
tree=unknown
if found=$(git -C "$root" rev-parse --verify HEAD 2>/dev/null); then
  commit=$found
  if status=$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null); then
    if [ -z "$status" ]; then tree=clean; else tree=dirty; fi
  fi
fi
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$root/build/CMakeCache.txt" 2>/dev/null || true)
[ -n "$build_type" ] || build_type=unconfigured
echo "$name ${version:-unknown} (commit $commit, $tree tree, $build_type build)"
