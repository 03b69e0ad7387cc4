#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Makes a TEST public-key infrastructure for a secured igmpc mission (DDS-Security: PKI-DH
# authentication, Access-Permissions access control, AES-GCM-GMAC encryption), with openssl and
# ECDSA prime256v1 keys. docs/security.md says what it protects.
#
# Usage: deploy/security/make-test-pki.sh OUTDIR [--robots N | --robot-ids LIST] [--days D]
#                                       [--org NAME]
#   --robots N   agent identities agent-0 .. agent-(N-1) (default 2; at most 1000)
#   --robot-ids LIST
#                agent identities for exactly these robot ids, comma separated ("0,7,12"):
#                a scenario's robots, however large their ids (launch-local.sh passes them)
#   --days D     validity of every certificate and permissions grant (default 3650)
#   --org NAME   organisation in every subject (default igmpc-test). Two PKIs made with the same
#                names are still strangers: each has its own CA keys.
#
# OUTDIR then holds (the names igmpc's --secure DIR looks for):
#   identity_ca.pem, permissions_ca.pem      the two CA certificates (their keys: ca/*.key.pem)
#   <process>.cert.pem, <process>.key.pem    identity of simulator, coordinator, agent-<id>
#   governance.xml, governance.p7s           domain rule, signed by the permissions CA
#   permissions-<process>.xml, .p7s          what each process may publish, signed likewise
#
# The keys are written unencrypted: a test PKI for one machine, not for a fleet in the field.
set -euo pipefail
if [ "${1:-}" = --version ]; then  # deploy/version.sh: version, commit, tree, build type
  exec "$(dirname "${BASH_SOURCE[0]}")/../version.sh" "$(basename "${BASH_SOURCE[0]}")"
fi

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | grep -v SPDX- | sed 's/^# \{0,1\}//'; }

out=""
robots=2
robot_ids=""
robots_given=0
days=3650
org="igmpc-test"
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --robots) robots="$2"; robots_given=1; shift 2 ;;
    --robot-ids) robot_ids="$2"; shift 2 ;;
    --days) days="$2"; shift 2 ;;
    --org) org="$2"; shift 2 ;;
    -*) echo "make-test-pki: unknown flag $1 (see --help)" >&2; exit 2 ;;
    *)
      if [ -n "$out" ]; then echo "make-test-pki: one OUTDIR expected" >&2; exit 2; fi
      out="$1"; shift ;;
  esac
done
[ -n "$out" ] || { echo "make-test-pki: OUTDIR missing (see --help)" >&2; exit 2; }
case "$robots" in ''|*[!0-9]*) echo "make-test-pki: --robots takes a count" >&2; exit 2 ;; esac
# One certificate per robot id: a count is only for small fleets numbered from 0.
[ ${#robots} -le 4 ] && [ "$robots" -le 1000 ] ||
  { echo "make-test-pki: --robots $robots: at most 1000 (--robot-ids names ids)" >&2; exit 2; }
ids=()
if [ -n "$robot_ids" ]; then
  [ "$robots_given" = 0 ] || { echo "make-test-pki: --robots or --robot-ids, not both" >&2; exit 2; }
  IFS=, read -r -a given <<<"$robot_ids"
  for id in "${given[@]}"; do
    # A robot id is an int32 >= 0 (scenario.proto): at most 10 digits and 2147483647.
    case "$id" in ''|*[!0-9]*) echo "make-test-pki: --robot-ids: '$id' is not a robot id" >&2; exit 2 ;; esac
    [ ${#id} -le 10 ] && [ "$id" -le 2147483647 ] ||
      { echo "make-test-pki: --robot-ids: $id is beyond 2147483647" >&2; exit 2; }
    case " ${ids[*]} " in *" $((10#$id)) "*) ;; *) ids+=("$((10#$id))") ;; esac
  done
else
  for ((robot = 0; robot < robots; robot++)); do ids+=("$robot"); done
fi
command -v openssl >/dev/null || { echo "make-test-pki: openssl not found" >&2; exit 1; }

mkdir -p "$out/ca"
out=$(cd "$out" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Topic names: common/runtime/igmpc/runtime/samples.cc. Partitions: common/runtime/igmpc/runtime/publisher_partition.cc.
topic() { echo "igmpc/$1"; }
simulator_topics=(step_clock geolocation/uav_pose geolocation/camera_observations
                  splam/pose_truth splam/range_bearing_observations heartbeat)
coordinator_topics=(geolocation/fused_estimate geolocation/plan heartbeat)
agent_topics=(geolocation/contribution geolocation/detection geolocation/step_report
              geolocation/command splam/command heartbeat)

subject() { echo "/O=$org/CN=$1"; }
# The grant's subject_name, in the RFC 2253 order Fast DDS compares (most specific first).
grant_subject() { echo "CN=$1,O=$org"; }

new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1" 2>/dev/null; }

cat >"$work/ca.cnf" <<'EOF'
[req]
distinguished_name = dn
[dn]
[ca]
basicConstraints = critical, CA:true
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[identity]
basicConstraints = critical, CA:false
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF

make_ca() {  # make_ca NAME: ca/NAME.key.pem and NAME.pem (self-signed)
  new_key "$out/ca/$1.key.pem"
  openssl req -new -x509 -sha256 -days "$days" -config "$work/ca.cnf" -extensions ca \
    -key "$out/ca/$1.key.pem" -subj "$(subject "igmpc $1")" -out "$out/$1.pem"
}
make_ca identity_ca
make_ca permissions_ca

processes=(simulator coordinator)
for robot in "${ids[@]}"; do processes+=("agent-$robot"); done

serial=1
for process in "${processes[@]}"; do
  new_key "$out/$process.key.pem"
  openssl req -new -sha256 -config "$work/ca.cnf" -key "$out/$process.key.pem" \
    -subj "$(subject "$process")" -out "$work/$process.csr"
  openssl x509 -req -sha256 -days "$days" -in "$work/$process.csr" \
    -CA "$out/identity_ca.pem" -CAkey "$out/ca/identity_ca.key.pem" -set_serial "$serial" \
    -extfile "$work/ca.cnf" -extensions identity -out "$out/$process.cert.pem" 2>/dev/null
  serial=$((serial + 1))
done
chmod 600 "$out"/*.key.pem "$out"/ca/*.key.pem

sign() {  # sign FILE.xml: FILE.p7s, S/MIME signed by the permissions CA
  openssl smime -sign -text -in "$1" -out "${1%.xml}.p7s" \
    -signer "$out/permissions_ca.pem" -inkey "$out/ca/permissions_ca.key.pem"
}

# Governance: no unauthenticated participant joins; every topic's data is encrypted and its
# discovery and liveliness messages protected; both read and write access are checked against
# the permissions. The domain rule covers every domain id launch-local.sh may pick.
cat >"$out/governance.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$out/governance.xml"

not_before=$(date -u +%Y-%m-%dT%H:%M:%S -d '1 day ago')
not_after=$(date -u +%Y-%m-%dT%H:%M:%S -d "$days days")

# permissions PROCESS PARTITION TOPIC...: PROCESS may publish TOPICs only in PARTITION, and
# subscribe to every igmpc topic in every mission partition; nothing else.
permissions() {
  local process=$1 partition=$2; shift 2
  local file="$out/permissions-$process.xml"
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$process">
      <subject_name>$(grant_subject "$process")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
        <publish>
          <topics>
EOF
    for name in "$@"; do echo "            <topic>$(topic "$name")</topic>"; done
    cat <<EOF
          </topics>
          <partitions>
            <partition>$partition</partition>
          </partitions>
        </publish>
        <subscribe>
          <topics>
            <topic>igmpc/*</topic>
          </topics>
          <partitions>
            <partition>simulator</partition>
            <partition>coordinator</partition>
            <partition>robot-*</partition>
          </partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$file"
  sign "$file"
}
permissions simulator simulator "${simulator_topics[@]}"
permissions coordinator coordinator "${coordinator_topics[@]}"
for robot in "${ids[@]}"; do
  permissions "agent-$robot" "robot-$robot" "${agent_topics[@]}"
done

echo "make-test-pki: ${#processes[@]} identities (${processes[*]}) in $out"
