#pragma once
// What the DDS Security tests share: a fresh CA with identities (scripts/make-certs.sh)
// and the Cyclone configuration of one identity (scripts/lib/dds_config.sh), the intruders'
// configurations (forge_intruder.sh) and what their injections must not change.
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

/// The intruder's configurations of tests/security/forge_intruder.sh CERTS (with
/// permissive.xml when `permissive_ac` names the shim), in fresh_dir(name); that folder.
std::string forge_intruder(const std::string& certs, const std::string& name,
                           const std::string& permissive_ac = "");

/// The secure mission in `out` is what it would be without intruders: no fleet process logged
/// a rejected sample (a plain fleet logs one for each injected sample, fault_test), its
/// trajectory is byte-identical to the plain run in `reference`, no POI was reported.
void expect_injections_changed_nothing(const std::string& reference, const std::string& out);

}  // namespace tcf::test
