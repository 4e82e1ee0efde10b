#pragma once
// The dashboard's web view: an HTTP server on 127.0.0.1 that serves the page (index.html,
// dashboard.js, dashboard.css, compiled in), the latest full frame at /api/state, the static
// environment (obstacles, map cells: state/environment_json.hpp) at /api/environment, and the
// frames as Server-Sent Events on /events: a page that connects gets the latest full frame
// and every delta since, then each new frame (state/web_frames.hpp). The caller decides
// when to publish (it throttles); the server only fans the frames out to every open page.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "dashboard/web/http_address.hpp"

namespace httplib {
class Server;
}

namespace tcf::dash {

class WebServer {
 public:
  /// Binds address (127.0.0.1 only) and starts serving on a background thread. Throws
  /// tcf::InputError naming the address if the port cannot be bound.
  explicit WebServer(const HttpAddress& address);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// The bound port (the chosen one when the address asked for port 0).
  int port() const { return port_; }
  /// "http://127.0.0.1:PORT/".
  std::string url() const;

  /// A full frame replaces everything kept (and is what /api/state and the page inline);
  /// a delta is kept after it, for pages that connect later. Wakes every event stream.
  void publish(std::string frame_json, bool full = true);
  /// The static world /api/environment serves (the page fetches it once); before a call,
  /// an empty one.
  void set_environment(std::string environment_json);
  /// Frames published so far.
  long published() const;
  /// Stops serving and closes every event stream; the destructor calls it.
  void stop();

 private:
  void install_routes();

  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  // The latest full frame first, then the deltas since, each with its sequence number.
  std::vector<std::pair<long, std::string>> frames_ = {{0, "{}"}};
  long sequence_ = 0;
  std::string environment_ = R"({"obstacles":[],"map_cells":[],"bounds":null})";
  bool stopping_ = false;
};

}  // namespace tcf::dash
