#pragma once
// The DDS profile of a short-lived client such as `tcf request`: the mission's loopback
// profile, but announcing itself only to the discovery ports of participant indices 0-4
// (like the agents, scripts/lib/agent_dds_config.sh). A client that announced itself to
// every index was discovered by every other client: a burst of N clients was N^2
// discovery sessions on top of the mission, and 100 of them slowed 16T-3R's lockstep to
// about 1 step/s (configs/dds/README.md). The client still finds a coordinator above index
// 4: that one announces itself to every index, at least every SPDPInterval (1 s).
#include <string>

namespace tcf::dds {

/// Indices whose discovery ports a client announces itself to: 0 .. kClientPeerIndices - 1.
inline constexpr int kClientPeerIndices = 5;

/// `xml` (a Cyclone profile) with its Peers element replaced by the discovery ports of
/// indices 0..4 in `domain_id` when it lists 127.0.0.1 without a port (every index, as
/// configs/dds/loopback.xml does); otherwise `xml` unchanged (multicast, a LAN profile).
std::string client_profile(const std::string& xml, int domain_id);

/// The client profile of a resolved configuration ("file://PATH" or inline XML, see
/// resolve_config): inline XML for Cyclone, or `config` unchanged when it is not loopback
/// unicast or cannot be read.
std::string client_config(const std::string& config, int domain_id);

}  // namespace tcf::dds
