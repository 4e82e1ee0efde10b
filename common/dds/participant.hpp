#pragma once
// One process's DDS participant, in a domain created with the project's configuration
// (configs/dds/loopback.xml unless told otherwise). Every TCF process takes
// --dds-config and --domain (add_dds_options).
#include <dds/dds.h>

#include <memory>
#include <string>

#include "common/dds/entity.hpp"

namespace CLI {
class App;
}

namespace tcf::dds {

struct DdsOptions {
  /// Cyclone configuration file. Empty: $CYCLONEDDS_URI if set, else the repository's
  /// configs/dds/loopback.xml (loopback only, no multicast).
  std::string config_path;
  /// Cyclone configuration as a string (XML or "file://..."); wins over config_path. For
  /// programs that derive their profile (client_config).
  std::string config_text;
  /// DDS domain id, 0..230; each test uses its own.
  int domain_id = 0;
};

/// Adds --dds-config and --domain to a command line.
void add_dds_options(CLI::App& app, DdsOptions& options);

/// The configuration the options select, as Cyclone's config string ("file://...").
std::string resolve_config(const DdsOptions& options);

/// Default configuration file: <source tree>/configs/dds/loopback.xml.
std::string default_config_path();

class Participant {
 public:
  /// Creates the domain with the resolved configuration (once per process and domain id;
  /// later participants share it) and a participant in it. `name` labels the participant
  /// (entity name) for diagnostics.
  Participant(const DdsOptions& options, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t get() const { return participant_.get(); }
  int domain_id() const { return domain_id_; }

 private:
  int domain_id_;
  std::shared_ptr<Entity> domain_;  // the domain entity, shared per domain id
  Entity participant_;              // deleted before the domain
};

}  // namespace tcf::dds
