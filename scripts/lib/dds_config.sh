#!/usr/bin/env bash
# Writes one process's Cyclone DDS configuration to stdout, derived from a profile of
# configs/dds/ (default lan.xml): the interface and peers of this fleet, packet loss for
# tests, DDS Security with one identity of scripts/make-certs.sh.
#
#   scripts/lib/dds_config.sh [--base FILE] [--interface NAME|ADDRESS] [--peers A,B,...]
#                             [--xmit-loss-percent P] [--secure DIR --identity NAME]
#
# --base FILE             profile to start from (default configs/dds/lan.xml)
# --interface IF          network interface by name (wlan0) or IPv4 address (192.168.1.20);
#                         default: lan.xml's ${TCF_DDS_INTERFACE:-wlan0}
# --peers LIST            comma-separated addresses or host names of every computer of the
#                         fleet (this one included): unicast discovery goes to each
# --xmit-loss-percent P   Cyclone drops P % of the packets it sends (Internal/Test/
#                         XmitLossiness), loss on loopback for quick tests
# --secure DIR            DDS Security with the certificates and documents in DIR
# --identity NAME         ... as identity NAME (DIR/NAME/cert.pem, key.pem, permissions.p7s)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
base="$repo/configs/dds/lan.xml"
interface=""
peers=""
loss=""
secure=""
identity=""
die() { echo "dds_config: $*" >&2; exit 2; }

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --base) base="${2:?--base needs a file}"; shift 2 ;;
    --interface) interface="${2:?--interface needs a name or address}"; shift 2 ;;
    --peers) peers="${2:?--peers needs a list}"; shift 2 ;;
    --xmit-loss-percent) loss="${2:?--xmit-loss-percent needs a number}"; shift 2 ;;
    --secure) secure="${2:?--secure needs a folder}"; shift 2 ;;
    --identity) identity="${2:?--identity needs a name}"; shift 2 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
done

[ -f "$base" ] || die "$base: --base: file not found"
if [ -n "$loss" ]; then
  [[ "$loss" =~ ^[0-9]+$ ]] && [ "$loss" -le 100 ] || die "--xmit-loss-percent: $loss is not in 0..100"
fi
if [ -n "$secure" ]; then
  [ -n "$identity" ] || die "--secure needs --identity NAME"
  secure="$(cd "$secure" 2>/dev/null && pwd)" || die "$secure: --secure: folder not found"
  for f in ca.pem governance.p7s "$identity/cert.pem" "$identity/key.pem" \
           "$identity/permissions.p7s"; do
    [ -f "$secure/$f" ] || die "$secure/$f: --secure: missing (made by scripts/make-certs.sh)"
  done
fi

# The security plugins ship inside Debian's libddsc package, outside the loader's path.
plugin_dir() {
  local lib
  lib="$(dpkg -L libddsc0debian 2>/dev/null | grep 'libdds_security_auth.so$' | head -n 1)"
  [ -n "$lib" ] || lib="$(find /usr/lib /usr/local/lib -name libdds_security_auth.so 2>/dev/null | head -n 1)"
  [ -n "$lib" ] || die "--secure: libdds_security_auth.so not found (Debian package libddsc0debian)"
  dirname "$lib"
}

# Tests' loss goes into the profile's Internal element; a profile without one (loopback.xml)
# also gets lan.xml's repair timings, or every lost packet would stall the lockstep for
# Cyclone's default NACK delays (13 steps/s instead of hundreds at 10 % loss).
test_loss=""
extra=""
if [ -n "$loss" ] && [ "$loss" != 0 ]; then
  test_loss="      <Test><XmitLossiness>$((loss * 10))</XmitLossiness></Test>"
  if ! grep -q '<Internal>' "$base"; then
    extra+="    <Internal>
$test_loss
$(grep -E '<(HeartbeatInterval|NackDelay|AutoReschedNackDelay)[ >]' "$repo/configs/dds/lan.xml")
    </Internal>
"
    test_loss=""
  fi
fi
if [ -n "$secure" ]; then
  plugins="$(plugin_dir)"
  extra+="    <Security>
      <Authentication>
        <Library path=\"$plugins/libdds_security_auth.so\" initFunction=\"init_authentication\" finalizeFunction=\"finalize_authentication\"/>
        <IdentityCA>file:$secure/ca.pem</IdentityCA>
        <IdentityCertificate>file:$secure/$identity/cert.pem</IdentityCertificate>
        <PrivateKey>file:$secure/$identity/key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path=\"$plugins/libdds_security_ac.so\" initFunction=\"init_access_control\" finalizeFunction=\"finalize_access_control\"/>
        <PermissionsCA>file:$secure/ca.pem</PermissionsCA>
        <Governance>file:$secure/governance.p7s</Governance>
        <Permissions>file:$secure/$identity/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path=\"$plugins/libdds_security_crypto.so\" initFunction=\"init_crypto\" finalizeFunction=\"finalize_crypto\"/>
      </Cryptographic>
    </Security>
"
fi

peer_lines=""
if [ -n "$peers" ]; then
  IFS=',' read -r -a list <<<"$peers"
  for p in "${list[@]}"; do
    [[ "$p" =~ ^[A-Za-z0-9._:-]+$ ]] || die "--peers: '$p' is not an address or host name"
    peer_lines+="        <Peer address=\"$p\"/>
"
  done
fi

if [ -n "$interface" ]; then
  if [[ "$interface" =~ ^[0-9]+\.[0-9]+\.[0-9]+\.[0-9]+$ ]]; then
    iface_attr="address=\"$interface\""
  else
    [[ "$interface" =~ ^[A-Za-z0-9._-]+$ ]] || die "--interface: '$interface' is not a name or address"
    iface_attr="name=\"$interface\""
  fi
fi

awk -v extra="$extra" -v peers="$peer_lines" -v iface="${iface_attr:-}" -v loss="$test_loss" '
  /<!-- peers -->/ && peers != "" { print; printf "%s", peers; skip = 1; next }
  /<!-- \/peers -->/ { skip = 0 }
  skip { next }
  /<NetworkInterface / && iface != "" { sub(/(name|address)="[^"]*"/, iface) }
  /<\/Domain>/ { printf "%s", extra }
  /<Internal>/ && loss != "" { print; print loss; next }
  { print }
' "$base"
