#include "common/dds/client_config.hpp"

#include <fmt/format.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace tcf::dds {

std::string client_profile(const std::string& xml, int domain_id) {
  static const std::regex every_index(
      R"(<Peers>\s*<Peer\s+address\s*=\s*"127\.0\.0\.1"\s*/>\s*</Peers>)");
  // Cyclone's default port mapping: PortBase 7400 + DomainGain 250 x domain + d1 10 +
  // ParticipantGain 2 x index (as scripts/lib/agent_dds_config.sh).
  const int port0 = 7400 + 250 * domain_id + 10;
  std::string peers = "<Peers>";
  for (int i = 0; i < kClientPeerIndices; ++i) {
    peers += fmt::format("<Peer address=\"127.0.0.1:{}\"/>", port0 + 2 * i);
  }
  peers += "</Peers>";
  return std::regex_replace(xml, every_index, peers, std::regex_constants::format_first_only);
}

std::string client_config(const std::string& config, int domain_id) {
  const std::string prefix = "file://";
  std::string xml = config;
  if (config.rfind(prefix, 0) == 0) {
    std::ifstream in(config.substr(prefix.size()));
    if (!in) return config;
    std::ostringstream text;
    text << in.rdbuf();
    xml = text.str();
  }
  const std::string profile = client_profile(xml, domain_id);
  return profile == xml ? config : profile;
}

}  // namespace tcf::dds
