#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The API reference cannot rot (docs/api.md, "API reference"): doxygen with docs/Doxyfile, run
# into WORK_DIR, prints no warning for the public headers it documents: no undocumented public
# type, member, function or enum value, no broken reference. Fails (never skips) when doxygen is
# not installed (deploy/bootstrap.sh installs it).
# Usage: api_docs_test.sh SOURCE_DIR WORK_DIR
set -uo pipefail
source=$1 work=$2
fail() { echo "api_docs_test: FAIL: $*" >&2; exit 1; }
command -v doxygen >/dev/null 2>&1 ||
  fail "doxygen is not installed: run deploy/bootstrap.sh (Debian package doxygen)"
rm -rf "$work"
mkdir -p "$work"
log=$work/warnings.log

# The Doxyfile's settings, with the output and the warnings redirected here (a later setting
# wins). Doxygen resolves the Doxyfile's INPUT from the repository root.
cd "$source" || fail "no source directory $source"
{ cat docs/Doxyfile; echo "OUTPUT_DIRECTORY = $work/out"; echo "WARN_LOGFILE = $log"; } |
  doxygen - >"$work/doxygen.out" 2>&1
status=$?
[ "$status" = 0 ] || { cat "$work/doxygen.out" >&2; fail "doxygen exited $status"; }
[ -f "$log" ] || fail "doxygen wrote no warning log $log"
[ -f "$work/out/html/index.html" ] || fail "doxygen wrote no $work/out/html/index.html"
if [ -s "$log" ] || [ -s "$work/doxygen.out" ]; then
  cat "$log" "$work/doxygen.out" >&2
  fail "doxygen printed warnings ($(grep -c 'warning:' "$log") in its log) for the public headers of docs/Doxyfile: document them with ///"
fi
echo "api_docs_test: doxygen documents the public headers of docs/Doxyfile with no warning"
