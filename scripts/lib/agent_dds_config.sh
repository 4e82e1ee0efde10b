#!/usr/bin/env bash
# Prints the DDS profile of one robot_agent process: BASE (configs/dds/loopback.xml) with a
# fixed participant index and, as discovery peers, only the unicast discovery ports of the
# automatic indices 0-19 (the sim, the coordinator, the dashboard, tools), so that agents do
# not discover each other (launch.sh; configs/dds/README.md).
#   scripts/lib/agent_dds_config.sh BASE DOMAIN INDEX
set -euo pipefail
base="${1:?base profile}" domain="${2:?domain id}" index="${3:?participant index}"
[[ "$domain" =~ ^[0-9]+$ ]] && [[ "$index" =~ ^[0-9]+$ ]] || { echo "agent_dds_config: bad domain or index" >&2; exit 2; }
# Cyclone's default port mapping: PortBase 7400 + DomainGain 250 * domain + offset d1 10
# + ParticipantGain 2 * index.
port0=$((7400 + 250 * domain + 10))
peers=""
for i in $(seq 0 19); do peers+="<Peer address=\"127.0.0.1:$((port0 + 2 * i))\"/>"; done
[ $((port0 + 2 * index)) -le 65535 ] || { echo "agent_dds_config: index $index too high for domain $domain" >&2; exit 2; }
sed -e "s|<ParticipantIndex>auto</ParticipantIndex>|<ParticipantIndex>$index</ParticipantIndex>|" \
    -e "s|<Peers>.*</Peers>|<Peers>$peers</Peers>|" "$base"
