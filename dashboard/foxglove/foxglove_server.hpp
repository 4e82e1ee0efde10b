#pragma once
// `dashboard --foxglove 127.0.0.1:PORT`: the channels of FoxgloveViews live over the Foxglove
// WebSocket protocol (ws_protocol.hpp), for Foxglove / Lichtblick's "Foxglove WebSocket"
// connection. websocketpp on standalone asio, in its own thread: publish() only queues
// (bounded) and wakes that thread, so DDS handling never waits on a socket. Each client
// has a bound on what may wait for its socket (`max_buffered_bytes`); a frame for a client
// already past it is dropped and counted, so a slow or stuck client costs the dashboard
// neither memory nor time.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dashboard/record/channel_spec.hpp"

namespace tcf::dash {

struct FoxgloveServerOptions {
  std::string host = "127.0.0.1";
  int port = 8765;  ///< 0 picks a free port
  std::string name = "tcf dashboard";
  /// Bytes that may wait in one client's send queue before its frames are dropped.
  std::size_t max_buffered_bytes = 4u << 20;
  /// The kernel's send buffer of each client's socket (SO_SNDBUF), fixed.
  std::size_t socket_send_buffer_bytes = 256u << 10;
  /// Messages that may wait for the server thread (all clients), beyond: dropped.
  std::size_t max_queued = 16384;
};

struct FoxgloveClientStats {
  int client = 0;  ///< 1, 2, ... in order of connection
  std::uint64_t sent = 0, dropped = 0;
  std::string closed;  ///< why the connection closed; empty while open
};

class FoxgloveServer {
 public:
  /// Listens at once; throws tcf::InputError when the address cannot be bound.
  explicit FoxgloveServer(FoxgloveServerOptions options);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  int port() const;
  /// A message of channel `spec` at log time `log_time_ns`; advertises a new channel to
  /// every client first. Any thread; never blocks on a socket.
  void publish(const ChannelSpec& spec, std::uint64_t log_time_ns, const std::string& data);
  /// The sim clock, sent to every client as a Time frame.
  void publish_time(std::uint64_t time_ns);
  /// Closes every connection and joins the server thread. Idempotent.
  void stop();

  /// Every client so far (also closed ones).
  std::vector<FoxgloveClientStats> client_stats() const;
  /// Messages dropped before the server thread took them (it fell behind).
  std::uint64_t queue_dropped() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcf::dash
