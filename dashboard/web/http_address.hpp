#pragma once
// The --http and --foxglove flags: "127.0.0.1:PORT". The dashboard serves on the loopback interface
// only (DESIGN.md, DDS on this machine): any other host is rejected.
#include <string>

namespace tcf::dash {

struct HttpAddress {
  std::string host = "127.0.0.1";  ///< always 127.0.0.1
  int port = 8080;                 ///< 0..65535; 0 picks a free port
};

/// Parses "127.0.0.1:PORT" (or ":PORT" / "PORT", meaning 127.0.0.1). Throws
/// tcf::InputError "<flag>: ..." for another host or a bad port.
HttpAddress parse_http_address(const std::string& text, const std::string& flag = "--http");

}  // namespace tcf::dash
