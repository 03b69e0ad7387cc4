#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Makes the Debian packages with `cpack -G DEB` and checks them with dpkg-deb: igmpc holds the
# binaries, scenarios, profiles and documents and depends on the shared libraries they link;
# igmpc-dev holds the libraries, headers and CMake package and depends on igmpc of the same
# version and the -dev packages the package finds again. Then igmpc is unpacked (not installed)
# into a folder, and the unpacked binary runs a shipped scenario by its relative name.
# Usage: deb_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
[ -n "$build" ] && [ -n "$work" ] || { echo "usage: deb_test.sh BUILD_DIR WORK_DIR" >&2; exit 2; }
rm -rf "$work"
mkdir -p "$work"
fail() { echo "deb_test: FAIL: $*" >&2; exit 1; }
(cd "$build" && nice -n 19 cpack -G DEB -B "$work" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log" >&2; fail "cpack -G DEB"; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
arch=$(dpkg --print-architecture)
apps=$work/igmpc_${version}_${arch}.deb
dev=$work/igmpc-dev_${version}_${arch}.deb
[ -f "$apps" ] && [ -f "$dev" ] || { ls "$work" >&2; fail "no $apps and $dev"; }

field() { dpkg-deb --field "$1" "$2"; }
expect_field() {  # expect_field DEB FIELD VALUE
  [ "$(field "$1" "$2")" = "$3" ] || fail "$(basename "$1"): $2 is '$(field "$1" "$2")', not '$3'"
}
expect_field "$apps" Package igmpc
expect_field "$apps" Version "$version"
expect_field "$apps" Architecture "$arch"
expect_field "$dev" Package igmpc-dev
expect_field "$dev" Version "$version"
dpkg-deb --info "$apps" >"$work/igmpc.info"
dpkg-deb --info "$dev" >"$work/igmpc-dev.info"
# The shared libraries the binaries link, as dpkg-shlibdeps names their Debian packages.
apps_depends=$(field "$apps" Depends)
depended=$(tr ',' '\n' <<<"$apps_depends" | sed 's/^ *//; s/ .*//')  # one package name a line
for package in libfastrtps2.9 libfastcdr1 libprotobuf32 coinor-libipopt1v5 libspdlog1.10 \
               libstdc++6 libc6; do
  # libspdlog1.10 is packaged as libspdlog1.10-fmt9.
  grep -qxF -e "$package" -e "$package-fmt9" <<<"$depended" ||
    fail "igmpc does not depend on $package: $apps_depends"
done
dev_depends=$(field "$dev" Depends)
for package in "igmpc (= $version)" libeigen3-dev libprotobuf-dev coinor-libipopt-dev \
               libfastrtps-dev libfastcdr-dev libspdlog-dev nlohmann-json3-dev; do
  grep -qF "$package" <<<"$dev_depends" || fail "igmpc-dev does not depend on $package: $dev_depends"
done

dpkg-deb --contents "$apps" | awk '{print $6}' >"$work/igmpc.contents"
dpkg-deb --contents "$dev" | awk '{print $6}' >"$work/igmpc-dev.contents"
for file in ./usr/bin/igmpc ./usr/bin/igmpc-simulator ./usr/bin/igmpc-agent \
            ./usr/bin/igmpc-coordinator ./usr/share/igmpc/fastdds_profiles.xml \
            ./usr/share/igmpc/scenarios/geolocation_paper.textproto \
            ./usr/share/igmpc/scenarios/splam_paper.textproto ./usr/share/doc/igmpc/LICENSE; do
  grep -qxF "$file" "$work/igmpc.contents" || fail "igmpc lacks $file"
done
for file in ./usr/lib/cmake/igmpc/igmpcConfig.cmake ./usr/lib/cmake/igmpc/igmpcConfigVersion.cmake \
            ./usr/lib/cmake/igmpc/igmpc-core-targets.cmake ./usr/lib/libigmpc_core.a \
            ./usr/include/igmpc/planning/geolocation_planner.h ./usr/include/igmpc/version.h; do
  grep -qxF "$file" "$work/igmpc-dev.contents" || fail "igmpc-dev lacks $file"
done
# Nothing in both packages (they would conflict); each holds its own kind of file.
if sort "$work/igmpc.contents" "$work/igmpc-dev.contents" | grep -v '/$' | uniq -d | grep .; then
  fail "files (above) are in both packages"
fi
if grep -E '\.a$|/include/' "$work/igmpc.contents"; then fail "igmpc holds development files"; fi
if grep -E '/usr/bin/.' "$work/igmpc-dev.contents"; then fail "igmpc-dev holds binaries"; fi

# Unpacked, the binary finds its scenarios beside it (usr/bin/../share/igmpc), before the
# source tree's: the unpacked copy is renamed to tell them apart.
mkdir -p "$work/root" "$work/elsewhere"
dpkg-deb -x "$apps" "$work/root"
packaged=$work/root/usr/share/igmpc/scenarios/geolocation_paper.textproto
sed -i 's/^name: .*/name: "from_the_package"/' "$packaged"
cd "$work/elsewhere"
"$work/root/usr/bin/igmpc" run scenarios/geolocation_paper.textproto --steps 2 --out run \
  >run.log 2>&1 || { cat run.log >&2; fail "the unpacked igmpc could not run a shipped scenario"; }
grep -q '"from_the_package"' run/run.json ||
  fail "the unpacked igmpc did not use the packaged scenario"
line=$("$work/root/usr/bin/igmpc" --version) || fail "the unpacked igmpc --version failed"
grep -qE "^igmpc $version \(commit ([0-9a-f]{40}|unknown), " <<<"$line" ||
  fail "the unpacked igmpc --version: $line"
echo "deb_test: $(basename "$apps") and $(basename "$dev") hold their files and dependencies"
