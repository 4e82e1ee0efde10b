#!/usr/bin/env bash
# Test tool: DDS configurations of an intruder into a fleet secured by scripts/make-certs.sh
# CERTS, which has an identity "intruder" (signed by the fleet's CA, granted nothing):
#   OUT/lenient.xml  its own governance turns access control off (signed by the fleet's CA,
#                    but it no longer matches the fleet's governance)
#   OUT/forged.xml   permissions granting it every topic, signed by a CA of its own
#   OUT/permissive.xml  (with PERMISSIVE_AC, the library of tests/security/permissive_ac.c)
#                    its valid identity and permissions, but an access-control plugin that
#                    allows every local check: it creates writers it is not granted, so only
#                    the fleet's checks of remote writers and readers can refuse it
#   tests/security/forge_intruder.sh CERTS OUT [PERMISSIVE_AC]
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
[ $# -ge 2 ] && [ $# -le 3 ] || { echo "forge_intruder: CERTS OUT [PERMISSIVE_AC] (see --help)" >&2; exit 2; }
certs="$(cd "$1" 2>/dev/null && pwd)" || { echo "forge_intruder: $1: CERTS folder not found" >&2; exit 2; }
mkdir -p "$2"
out="$(cd "$2" && pwd)"
repo="$(cd "$(dirname "$0")/../.." && pwd)"
loopback="$repo/configs/dds/loopback.xml"
permissive="${3:-}"
[ -z "$permissive" ] || [ -f "$permissive" ] || { echo "forge_intruder: $permissive: not found" >&2; exit 2; }
[ -f "$certs/intruder/cert.pem" ] || { echo "forge_intruder: $certs has no intruder identity" >&2; exit 2; }
config="$(bash "$repo/scripts/lib/dds_config.sh" --base "$loopback" --secure "$certs" --identity intruder)"
sign() {  # in out ca key
  openssl smime -sign -in "$1" -text -nodetach -signer "$3" -inkey "$4" -out "$2"
}

# Lenient: the fleet's governance without access control, signed by the fleet's CA.
sed -e 's|<enable_join_access_control>true|<enable_join_access_control>false|' \
    -e 's|<enable_read_access_control>true|<enable_read_access_control>false|' \
    -e 's|<enable_write_access_control>true|<enable_write_access_control>false|' \
    "$certs/governance.xml" >"$out/lenient-governance.xml"
sign "$out/lenient-governance.xml" "$out/lenient-governance.p7s" "$certs/ca.pem" "$certs/ca.key"
echo "$config" | sed "s|file:$certs/governance.p7s|file:$out/lenient-governance.p7s|" >"$out/lenient.xml"

# Forged: its own CA signs permissions for everything and a copy of the fleet's governance.
openssl ecparam -name prime256v1 -genkey -noout -out "$out/forged-ca.key" 2>/dev/null
openssl req -x509 -new -key "$out/forged-ca.key" -sha256 -days 30 -subj "/O=TCF/CN=TCF test CA" \
  -out "$out/forged-ca.pem" 2>/dev/null
sed -e 's|<publish>.*</publish>||' -e 's|<subscribe>.*</subscribe>||' \
    -e 's|</domains>|</domains><publish><topics><topic>*</topic><topic>*/*</topic><topic>*/*/*</topic></topics></publish><subscribe><topics><topic>*</topic><topic>*/*</topic><topic>*/*/*</topic></topics></subscribe>|' \
    "$certs/intruder/permissions.xml" >"$out/forged-permissions.xml"
grep -q '<publish>' "$out/forged-permissions.xml"
sign "$out/forged-permissions.xml" "$out/forged-permissions.p7s" "$out/forged-ca.pem" "$out/forged-ca.key"
sign "$certs/governance.xml" "$out/forged-governance.p7s" "$out/forged-ca.pem" "$out/forged-ca.key"
echo "$config" | sed -e "s|<PermissionsCA>file:$certs/ca.pem|<PermissionsCA>file:$out/forged-ca.pem|" \
  -e "s|file:$certs/governance.p7s|file:$out/forged-governance.p7s|" \
  -e "s|file:$certs/intruder/permissions.p7s|file:$out/forged-permissions.p7s|" >"$out/forged.xml"
grep -q "forged-permissions.p7s" "$out/forged.xml"

# Permissive: the same valid documents, the stock access-control plugin inside the shim.
if [ -n "$permissive" ]; then
  echo "$config" | sed -E "s|<Library path=\"[^\"]*libdds_security_ac.so\" initFunction=\"init_access_control\" finalizeFunction=\"finalize_access_control\"/>|<Library path=\"$permissive\" initFunction=\"init_permissive_access_control\" finalizeFunction=\"finalize_permissive_access_control\"/>|" >"$out/permissive.xml"
  grep -q "init_permissive_access_control" "$out/permissive.xml"
fi
