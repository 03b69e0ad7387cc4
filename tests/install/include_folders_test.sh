#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Each target exports only its own include folder (common/NAME), so the compiler itself keeps a
# file to its layer: with the include path a target gives its users, the headers of that target
# and of the targets it links are found, and the headers of any other layer are not (GCC's
# "No such file" or Clang's "file not found"; any other compiler error fails the test).
# Usage: include_folders_test.sh CXX WORK_DIR TARGET "INCLUDE_DIRS;..." visible:HEADER... hidden:HEADER...
set -uo pipefail
cxx=${1:?usage: include_folders_test.sh CXX WORK_DIR TARGET INCLUDE_DIRS CASES...}
work=$2 target=$3 dirs=$4
shift 4
mkdir -p "$work"
flags=()
IFS=';' read -r -a list <<<"$dirs"
for dir in "${list[@]}"; do [ -n "$dir" ] && flags+=("-I$dir"); done
failed=0
for case in "$@"; do
  kind=${case%%:*} header=${case#*:}
  source=$work/$target-$(echo "$header" | tr '/.' '__').cc
  printf '#include "%s"\n' "$header" >"$source"
  if output=$("$cxx" -std=c++20 -fsyntax-only "${flags[@]}" "$source" 2>&1); then
    if [ "$kind" = hidden ]; then
      echo "include_folders: $target's users can include $header, which is outside its layers"
      failed=1
    fi
  elif [ "$kind" = visible ]; then
    echo "include_folders: $target's users cannot include $header:"; echo "$output" | head -5
    failed=1
  elif ! grep -qE "$header: No such file|'$header' file not found" <<<"$output"; then
    echo "include_folders: $header failed for another reason than not being found:"
    echo "$output" | head -5
    failed=1
  fi
done
[ $failed -eq 0 ] && echo "include_folders: $target sees its own layers and no other"
exit $failed
