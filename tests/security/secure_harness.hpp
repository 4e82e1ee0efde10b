#pragma once
// What the DDS Security tests share: a fresh CA with identities (scripts/make-certs.sh)
// and the Cyclone configuration of one identity (scripts/lib/dds_config.sh).
#include <string>
#include <vector>

#include "tests/integration/harness.hpp"

namespace tcf::test {

/// A fresh CA and identities for 6T-2R (robots 0 and 1; sim, coordinator, dashboard,
/// request) plus `extra` identities granted nothing, in fresh_dir(name)/certs.
std::string make_certs(const std::string& name, const std::vector<std::string>& extra = {});

/// Writes the loopback profile secured with identity `identity` of `certs` to `path`;
/// returns the environment entry "CYCLONEDDS_URI=file://PATH" that selects it.
std::string secure_env(const std::string& certs, const std::string& identity,
                       const std::string& path);

}  // namespace tcf::test
