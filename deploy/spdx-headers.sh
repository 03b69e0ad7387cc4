#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Puts "SPDX-License-Identifier: Apache-2.0" into the first comment of every source file git
# tracks that lacks it: C++ (.h .cc .cpp .in of C++), CMake (CMakeLists.txt, .cmake), shell
# (.sh), Python (.py), Protobuf and IDL (.proto .idl), Markdown (.md, as an HTML comment) and
# text scenarios (.textproto). A file that has the identifier anywhere in its first 5 lines is
# left alone; a script's #! line stays first. Generated, vendored and data files (LICENSE,
# .json, .xml, .csv, regression inputs) are not touched.
# Usage: deploy/spdx-headers.sh [--check] [PATH...]   (default: the whole repository)
#   --check  change nothing; list the files that lack the identifier and exit 1 if any do.
set -euo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
if [ "${1:-}" = -h ] || [ "${1:-}" = --help ]; then sed -n '3,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0; fi
cd "$root"
git rev-parse --is-inside-work-tree >/dev/null 2>&1 ||
  { echo "spdx-headers: $root is not a git checkout: it reads the files git tracks" >&2; exit 1; }
tag="SPDX-License-Identifier: Apache-2.0"

comment_for() {  # the comment line for FILE, or nothing if the file is not one we mark
  case "$1" in
    tests/fuzz/regressions/*|*/bad/*) ;;  # inputs whose line numbers their expected messages name
    *.h|*.cc|*.cpp|*.hpp|*.cc.in|*.h.in|*.idl|*.proto) echo "// $tag" ;;
    CMakeLists.txt|*/CMakeLists.txt|*.cmake|*.cmake.in|*.sh|*.py|*.textproto|*.cff|Dockerfile|*/Dockerfile|*.yml) echo "# $tag" ;;
    *.md) echo "<!-- $tag -->" ;;
  esac
}

missing=0
while IFS= read -r -d '' file; do
  comment=$(comment_for "$file")
  [ -n "$comment" ] || continue
  [ -f "$file" ] || continue
  head -n 5 "$file" | grep -qF "$tag" && continue
  missing=$((missing + 1))
  if [ $check = 1 ]; then echo "$file"; continue; fi
  tmp=$(mktemp)
  if head -n 1 "$file" | grep -q '^#!'; then
    { head -n 1 "$file"; echo "$comment"; tail -n +2 "$file"; } >"$tmp"
  else
    { echo "$comment"; cat "$file"; } >"$tmp"
  fi
  chmod --reference="$file" "$tmp"
  mv "$tmp" "$file"
  echo "spdx-headers: $file"
done < <(git ls-files -z -- "${@:-.}")
if [ $check = 1 ] && [ $missing -gt 0 ]; then
  echo "spdx-headers: $missing files lack '$tag'" >&2
  exit 1
fi
