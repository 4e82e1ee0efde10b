#pragma once
// Errors from the Cyclone DDS C API: every call is checked and a failure names the call.
#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace tcf::dds {

/// A DDS call failed; what() is "<call>: <Cyclone's reason>".
class DdsError : public std::runtime_error {
 public:
  explicit DdsError(const std::string& message) : std::runtime_error(message) {}
};

/// Throws DdsError naming `call` when `rc` is a negative Cyclone return code.
inline dds_return_t check(dds_return_t rc, const char* call) {
  if (rc < 0) throw DdsError(std::string(call) + ": " + dds_strretcode(rc));
  return rc;
}

}  // namespace tcf::dds
