#include "common/dds/participant.hpp"

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "common/core/error.hpp"
#include "common/dds/error.hpp"
#include "common/dds/qos.hpp"

namespace tcf::dds {

void add_dds_options(CLI::App& app, DdsOptions& options) {
  app.add_option("--dds-config", options.config_path,
                 "Cyclone DDS configuration XML (default: $CYCLONEDDS_URI, else "
                 "configs/dds/loopback.xml)");
  app.add_option("--domain", options.domain_id, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
}

std::string default_config_path() {
  return (std::filesystem::path(TCF_SOURCE_DIR) / "configs" / "dds" / "loopback.xml").string();
}

std::string resolve_config(const DdsOptions& options) {
  if (!options.config_text.empty()) return options.config_text;
  std::string path = options.config_path;
  if (path.empty()) {
    const char* env = std::getenv("CYCLONEDDS_URI");
    if (env != nullptr && *env != '\0') {
      // A file:// URI must name a readable file (inline XML is passed on as it is).
      const std::string uri = env;
      const std::string prefix = "file://";
      if (uri.rfind(prefix, 0) == 0 && !std::ifstream(uri.substr(prefix.size()))) {
        throw InputError(uri.substr(prefix.size()) +
                         ": CYCLONEDDS_URI: cannot open DDS configuration file");
      }
      return uri;
    }
    path = default_config_path();
  }
  if (!std::ifstream(path)) {
    throw InputError(path + ": --dds-config: cannot open DDS configuration file");
  }
  return "file://" + std::filesystem::absolute(path).string();
}

namespace {
// Cyclone allows one explicitly created domain per id and process; participants of the
// same id share it and the last one to go deletes it.
std::shared_ptr<Entity> acquire_domain(int domain_id, const std::string& config) {
  static std::mutex mutex;
  static std::map<int, std::weak_ptr<Entity>> domains;
  const std::lock_guard lock(mutex);
  if (auto existing = domains[domain_id].lock()) return existing;
  const dds_entity_t domain =
      dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.c_str());
  check(domain, "dds_create_domain");
  auto created = std::make_shared<Entity>(domain);
  domains[domain_id] = created;
  return created;
}
}  // namespace

Participant::Participant(const DdsOptions& options, const std::string& name)
    : domain_id_(options.domain_id) {
  domain_ = acquire_domain(options.domain_id, resolve_config(options));
  Qos qos;
  dds_qset_entity_name(qos.get(), name.c_str());
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos.get(), nullptr);
  check(participant, "dds_create_participant");
  participant_ = Entity(participant);
}

Participant::~Participant() {
  participant_.reset();
  domain_.reset();
}

}  // namespace tcf::dds
