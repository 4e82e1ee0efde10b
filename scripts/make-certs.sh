#!/usr/bin/env bash
# Makes everything DDS Security needs for a TCF fleet into DIR (openssl): a test CA (used as
# identity CA and permissions CA), one identity per process (certificate and private key),
# the governance document (authenticated participants only; discovery, liveliness and
# payload encrypted; read and write access control on every topic) and for each identity a
# permissions document granting it only its own topics, all signed by the CA. For tests and
# trials: the CA's private key stays in DIR; never commit DIR.
#
#   scripts/make-certs.sh DIR [--robots 0,1,2 | --scenario FILE] [--identity NAME]...
#
# --robots LIST      robot ids that get an identity rN (default 0..9)
# --scenario FILE    the robot ids of this scenario instead (needs build/bin/coordinator)
# --identity NAME    also an identity NAME that may publish and read nothing, e.g. a
#                    participant that is authenticated but has no permission (tests)
# --days N           validity of the certificates (default 3650)
#
# Identities: sim, coordinator, dashboard, request (the `tcf request` client), rN.
# Per process: DIR/NAME/{cert.pem,key.pem,permissions.xml,permissions.p7s}; DIR/ca.pem,
# DIR/governance.{xml,p7s}. scripts/launch.sh --secure DIR runs the fleet with them.
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
dir=""
robots="0,1,2,3,4,5,6,7,8,9"
scenario=""
extra=()
days=3650
die() { echo "make-certs: $*" >&2; exit 2; }

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --robots) robots="${2:?--robots needs a list}"; shift 2 ;;
    --scenario) scenario="${2:?--scenario needs a file}"; shift 2 ;;
    --identity) extra+=("${2:?--identity needs a name}"); shift 2 ;;
    --days) days="${2:?--days needs a number}"; shift 2 ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) [ -z "$dir" ] || die "one DIR only ($dir, $1)"; dir="$1"; shift ;;
  esac
done
[ -n "$dir" ] || die "DIR missing (see --help)"
command -v openssl >/dev/null || die "openssl not found (Debian package openssl)"
[[ "$days" =~ ^[0-9]+$ ]] || die "--days: $days is not a whole number"
if [ -n "$scenario" ]; then
  [ -f "$scenario" ] || die "$scenario: --scenario: file not found"
  coordinator="${TCF_BIN_DIR:-$repo/build/bin}/coordinator"
  [ -x "$coordinator" ] || die "--scenario needs $coordinator (scripts/build.sh), or use --robots"
  robots="$("$coordinator" --scenario "$scenario" --print-robots | tr ' ' ',')" || exit 2
fi
IFS=',' read -r -a robot_ids <<<"$robots"
for id in "${robot_ids[@]}"; do
  [[ "$id" =~ ^[0-9]+$ ]] || die "--robots: '$id' is not a robot id"
done
for name in "${extra[@]}"; do
  [[ "$name" =~ ^[a-z][a-z0-9_-]*$ ]] || die "--identity: '$name' is not a name ([a-z][a-z0-9_-]*)"
done

mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
umask 077  # private keys readable by their owner only
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Test CA: EC P-256, self-signed.
openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca.key" 2>/dev/null
openssl req -x509 -new -key "$dir/ca.key" -sha256 -days "$days" -subj "/O=TCF/CN=TCF test CA" \
  -out "$dir/ca.pem" 2>/dev/null

# S/MIME signature by the CA. Opaque (-nodetach): the document travels base64-encoded
# inside the signature, as DDS Security sends it in the authentication handshake.
sign() {  # in out
  openssl smime -sign -in "$1" -text -nodetach -signer "$dir/ca.pem" -inkey "$dir/ca.key" \
    -out "$2"
}

domains='<domains><id_range><min>0</min><max>230</max></id_range></domains>'
cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$dir/governance.xml" "$dir/governance.p7s"

topics() {  # topic...
  local t
  printf '<topics>'
  for t in "$@"; do printf '<topic>%s</topic>' "$t"; done
  printf '</topics>'
}
# Patterns, not names, where a process serves every robot: the robot ids of the scenario
# need not be known here. "*" does not cross "/" in every matcher: one pattern per depth.
everything=('*' '*/*' '*/*/*')

# Topics of each identity: what it publishes | what it reads.
publishes() {  # name
  case "$1" in
    sim) topics sim/truth 'r*/truth' 'h*/truth' 'r*/camera/image' 'r*/camera/preview' ;;
    coordinator) topics 'r*/task_sequence' mission/status mission/task_status mission/replan \
                   mission/task_request_reply sim/control ;;
    request) topics mission/task_request ;;
    r*) topics "$1/cmd_vel" fleet/announce fleet/state fleet/path mission/task_status \
          poi/estimates poi/detections ;;
  esac
}
subscribes() {  # name
  case "$1" in
    # sim/agent_hosts, sim/host_cmd_vel: the batched lockstep of an agent process hosting
    # several robots, which no robot identity may write (each robot is its own identity).
    sim) topics 'r*/cmd_vel' 'mission/*' 'fleet/*' sim/control sim/agent_hosts sim/host_cmd_vel ;;
    coordinator|dashboard) topics "${everything[@]}" ;;
    request) topics mission/task_request_reply mission/status ;;
    r*) topics "$1/truth" sim/control "$1/task_sequence" "$1/camera/image" 'mission/*' 'fleet/*' \
          'poi/*' ;;
  esac
}

identity() {  # name
  local name="$1" d="$dir/$1"
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem" 2>/dev/null
  openssl req -new -key "$d/key.pem" -subj "/O=TCF/CN=$name" -out "$work/$name.csr" 2>/dev/null
  openssl x509 -req -in "$work/$name.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca.key" \
    -CAcreateserial -CAserial "$work/ca.srl" -days "$days" -sha256 -out "$d/cert.pem" 2>/dev/null
  local pub sub rule=""
  pub="$(publishes "$name")"
  sub="$(subscribes "$name")"
  [ -n "$pub" ] && rule+="<publish>$pub</publish>"
  [ -n "$sub" ] && rule+="<subscribe>$sub</subscribe>"
  cat >"$d/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name,O=TCF</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>
      <allow_rule>
        $domains
        $rule
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$d/permissions.xml" "$d/permissions.p7s"
}

names=(sim coordinator dashboard request)
for id in "${robot_ids[@]}"; do names+=("r$id"); done
names+=("${extra[@]}")
for name in "${names[@]}"; do identity "$name"; done
echo "make-certs: CA and identities ${names[*]} in $dir"
