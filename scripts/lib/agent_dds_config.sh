#!/usr/bin/env bash
# Prints the DDS profile of the robot_agent processes: BASE (configs/dds/loopback.xml) with,
# as discovery peers, only the unicast discovery ports of participant indices 0-4 (where the
# sim, started first, is) instead of every index, so that agents do not discover each other
# (launch.sh; configs/dds/README.md). The participant index stays automatic: a fixed one
# fails when another program holds its port (test domains map to ephemeral ports).
#   scripts/lib/agent_dds_config.sh BASE DOMAIN
set -euo pipefail
base="${1:?base profile}" domain="${2:?domain id}"
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 230 ] || { echo "agent_dds_config: bad domain $domain" >&2; exit 2; }
# Cyclone's default port mapping: PortBase 7400 + DomainGain 250 * domain + offset d1 10
# + ParticipantGain 2 * index.
port0=$((7400 + 250 * domain + 10))
peers=""
for i in 0 1 2 3 4; do peers+="<Peer address=\"127.0.0.1:$((port0 + 2 * i))\"/>"; done
sed -e "s|<Peers>.*</Peers>|<Peers>$peers</Peers>|" "$base"
