#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The layers of docs/architecture.md, checked on every #include of the tree: a file may include
# only the igmpc folders its layer may see, and the core sees no middleware, solver, file format
# or I/O library. Prints each include that breaks a rule (file:line) and exits 1 if any does.
# Usage: layering_test.sh SOURCE_DIR
set -uo pipefail
root=${1:?usage: layering_test.sh SOURCE_DIR}
cd "$root/common" || { echo "layering_test: no $root/common" >&2; exit 1; }
core="constraints core estimation mission models objectives planning sensors simulation"
# Where a layer folder lives: common/core/igmpc/FOLDER for the core, common/FOLDER/igmpc/FOLDER
# for every other target (each target exports only its own common/NAME).
path_of() {
  case " $core " in
    *" $1 "*) echo "core/igmpc/$1" ;;
    *) echo "$1/igmpc/$1" ;;
  esac
}
# layer folder | igmpc folders it may include (besides its own)
rules=(
  "constraints|$core" "core|$core" "estimation|$core" "mission|$core" "models|$core"
  "objectives|$core" "planning|$core" "sensors|$core" "simulation|$core"
  "report|$core"
  "build_info|$core"
  "scenario|$core report"
  "experiments|$core report scenario build_info"
  "bench|$core report scenario"
  "refine|$core"
  "runtime|$core report"
  "dds|$core runtime report"
  "runtime_cli|$core runtime dds report scenario build_info"
  "viewer|$core runtime"
)
# Known exceptions ("folder/file:included folder"), each with its reason. None today.
exceptions=()
broken=0
check() {  # check FOLDER ALLOWED...: the includes of FOLDER's own files (not its subfolders)
  local folder=$1; shift
  local allowed=" $folder $* "
  local file line target
  while IFS=: read -r file line target; do
    [[ $allowed == *" $target "* ]] && continue
    local exception
    for exception in "${exceptions[@]}"; do
      [ "$exception" = "$file:$target" ] && continue 2
    done
    echo "layering: $file:$line includes igmpc/$target/, outside its layer ($folder may see: $*)"
    broken=$((broken + 1))
  done < <(cd "$(path_of "$folder")/.." && find "$folder" -maxdepth 1 -type f \( -name '*.h' -o -name '*.cc' -o -name '*.in' \) \
             -exec grep -nHoE '#include "igmpc/[a-z_]+/' {} + |
           sed -E 's|#include "igmpc/([a-z_]+)/|\1|')
}
for rule in "${rules[@]}"; do
  folder=${rule%%|*}
  # shellcheck disable=SC2086
  check "$folder" ${rule#*|}
done
# The core target: Eigen and the standard library only, no I/O.
for folder in $core; do
  while IFS= read -r hit; do
    echo "layering: $hit: the core sees no middleware, solver, file format, logging or I/O"
    broken=$((broken + 1))
  done < <(grep -nHE '#include (<(fastdds|fastrtps|fastcdr|coin|Ip[A-Z]|google/protobuf|spdlog|fmt|nlohmann|CLI|fstream|iostream|filesystem)|"igmpc/logging.h")' \
             core/igmpc/"$folder"/*.h core/igmpc/"$folder"/*.cc 2>/dev/null)
done
# The runtime is middleware-free: Fast DDS and the generated wire types are the adapter's alone.
while IFS= read -r hit; do
  echo "layering: $hit: the runtime sees no Fast DDS (the adapter igmpc::dds does)"
  broken=$((broken + 1))
done < <(grep -nHE '#include [<"](fastdds|fastrtps|fastcdr)/|#include "igmpc(PubSubTypes)?\.h"' \
           runtime/igmpc/runtime/*.h runtime/igmpc/runtime/*.cc 2>/dev/null)
if [ $broken -gt 0 ]; then
  echo "layering: $broken includes break the layers of docs/architecture.md" >&2
  exit 1
fi
echo "layering: every include keeps to its layer"
