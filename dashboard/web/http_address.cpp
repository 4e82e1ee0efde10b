#include "dashboard/web/http_address.hpp"

#include <fmt/format.h>

#include <charconv>

#include "common/core/error.hpp"

namespace tcf::dash {

HttpAddress parse_http_address(const std::string& text, const std::string& flag) {
  HttpAddress address;
  std::string host;
  std::string port = text;
  const auto colon = text.rfind(':');
  if (colon != std::string::npos) {
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  if (!host.empty() && host != "127.0.0.1") {
    throw InputError(fmt::format("{}: '{}': the dashboard binds 127.0.0.1 only (got host '{}')",
                                 flag, text, host));
  }
  int value = -1;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value < 0 ||
      value > 65535) {
    throw InputError(fmt::format("{}: '{}': port must be an integer in 0..65535", flag, text));
  }
  address.port = value;
  return address;
}

}  // namespace tcf::dash
