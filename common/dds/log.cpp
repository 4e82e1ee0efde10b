#include "common/dds/log.hpp"

namespace tcf::log {
namespace {
std::string& name_storage() {
  static std::string name = "tcf";
  return name;
}
}  // namespace

void set_process_name(std::string name) { name_storage() = std::move(name); }
const std::string& process_name() { return name_storage(); }

void write_line(const char* level, const std::string& message) {
  std::fprintf(stderr, "[%s] %s: %s\n", name_storage().c_str(), level, message.c_str());
  std::fflush(stderr);
}

}  // namespace tcf::log
