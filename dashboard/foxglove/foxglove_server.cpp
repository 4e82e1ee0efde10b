#include "dashboard/foxglove/foxglove_server.hpp"

// websocketpp is header-only and slow to compile: it stays in this one file, compiled as
// C++17 (websocketpp 0.8.2's template-id constructors are ill-formed in C++20).
#define ASIO_STANDALONE
#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "common/core/error.hpp"
#include "dashboard/foxglove/ws_protocol.hpp"

namespace tcf::dash {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

}  // namespace

struct FoxgloveServer::Impl {
  // What publish() hands the server thread.
  struct Event {
    enum class Kind { kAdvertise, kMessage, kTime } kind;
    std::uint32_t channel = 0;
    std::uint64_t ns = 0;
    std::string data;
    ChannelSpec spec;  // kAdvertise
  };

  struct Client {
    Server::connection_ptr connection;
    std::size_t stats;                             // index into Impl::stats
    std::map<std::uint32_t, std::uint32_t> subs;   // subscription id -> channel id
    std::map<std::uint32_t, std::uint32_t> by_ch;  // channel id -> subscription id
  };

  FoxgloveServerOptions options;
  Server server;
  std::thread thread;
  std::atomic<bool> running{false};
  int port = 0;

  // Publisher side (any thread).
  std::mutex queue_mutex;
  std::deque<Event> queue;
  std::map<std::string, std::uint32_t> channel_ids;  // topic -> id
  std::uint64_t queue_dropped = 0;
  std::atomic<bool> wake_pending{false};

  // Server thread only, but for the stats (read by client_stats() under stats_mutex).
  std::map<std::uint32_t, ChannelSpec> channels;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  mutable std::mutex stats_mutex;
  std::vector<FoxgloveClientStats> stats;

  void send_text(const Client& c, const std::string& text) {
    c.connection->send(text, websocketpp::frame::opcode::text);
  }

  // Sends a binary frame unless the client already has too much waiting.
  void send_binary(const Client& c, const std::string& frame) {
    FoxgloveClientStats& s = stats[c.stats];
    if (c.connection->get_buffered_amount() > options.max_buffered_bytes) {
      ++s.dropped;
      return;
    }
    const auto ec = c.connection->send(frame, websocketpp::frame::opcode::binary);
    ++(ec ? s.dropped : s.sent);
  }

  void on_open(Hdl hdl) {
    Client c;
    c.connection = server.get_con_from_hdl(hdl);
    {
      std::lock_guard lock(stats_mutex);
      c.stats = stats.size();
      stats.push_back({static_cast<int>(stats.size()) + 1, 0, 0, ""});
    }
    send_text(c, ws::server_info(options.name));
    if (!channels.empty()) send_text(c, advertise_all());
    clients.emplace(hdl, std::move(c));
  }

  void on_close(Hdl hdl) {
    const auto found = clients.find(hdl);
    if (found == clients.end()) return;
    const auto& con = found->second.connection;
    std::lock_guard lock(stats_mutex);
    stats[found->second.stats].closed =
        con->get_ec() ? con->get_ec().message()
                      : "close code " + std::to_string(con->get_remote_close_code());
    clients.erase(found);
  }

  std::string advertise_all() const {
    std::vector<std::uint32_t> ids;
    std::vector<const ChannelSpec*> specs;
    for (const auto& [id, spec] : channels) {
      ids.push_back(id);
      specs.push_back(&spec);
    }
    return ws::advertise(ids, specs);
  }

  void on_message(Hdl hdl, const Server::message_ptr& message) {
    const auto found = clients.find(hdl);
    if (found == clients.end() || message->get_opcode() != websocketpp::frame::opcode::text) {
      return;
    }
    Client& c = found->second;
    ws::Request request;
    try {
      request = ws::parse_request(message->get_payload());
    } catch (const std::exception&) {
      return;  // not the protocol's JSON: ignored, as the spec allows
    }
    for (const auto& [id, channel] : request.subscriptions) {
      if (channels.count(channel) == 0) continue;
      c.subs[id] = channel;
      c.by_ch[channel] = id;
    }
    for (const std::uint32_t id : request.unsubscriptions) {
      const auto sub = c.subs.find(id);
      if (sub == c.subs.end()) continue;
      c.by_ch.erase(sub->second);
      c.subs.erase(sub);
    }
  }

  void drain() {
    wake_pending = false;
    std::deque<Event> events;
    {
      std::lock_guard lock(queue_mutex);
      events.swap(queue);
    }
    std::lock_guard lock(stats_mutex);
    for (Event& e : events) {
      if (e.kind == Event::Kind::kAdvertise) {
        const ChannelSpec& spec = channels[e.channel] = std::move(e.spec);
        const std::string text = ws::advertise({e.channel}, {&spec});
        for (auto& [hdl, c] : clients) send_text(c, text);
      } else if (e.kind == Event::Kind::kTime) {
        const std::string frame = ws::time_frame(e.ns);
        for (auto& [hdl, c] : clients) send_binary(c, frame);
      } else {
        for (auto& [hdl, c] : clients) {
          const auto sub = c.by_ch.find(e.channel);
          if (sub != c.by_ch.end()) send_binary(c, ws::message_frame(sub->second, e.ns, e.data));
        }
      }
    }
  }

  void push(Event event) {
    {
      std::lock_guard lock(queue_mutex);
      if (queue.size() >= options.max_queued && event.kind != Event::Kind::kAdvertise) {
        ++queue_dropped;
        return;
      }
      queue.push_back(std::move(event));
    }
    if (!wake_pending.exchange(true)) asio::post(server.get_io_service(), [this] { drain(); });
  }
};

FoxgloveServer::FoxgloveServer(FoxgloveServerOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = std::move(options);
  m.server.clear_access_channels(websocketpp::log::alevel::all);
  m.server.clear_error_channels(websocketpp::log::elevel::all);
  m.server.init_asio();
  m.server.set_reuse_addr(true);
  m.server.set_validate_handler([&m](Hdl hdl) {
    const auto con = m.server.get_con_from_hdl(hdl);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p == ws::kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    }
    return false;  // the protocol requires the subprotocol
  });
  // A fixed kernel send buffer per client (Linux grows it to tcp_wmem's 4 MB otherwise):
  // what waits for a slow client stays in the queue this server bounds and counts.
  m.server.set_socket_init_handler([&m](Hdl, asio::ip::tcp::socket& socket) {
    asio::error_code ignored;  // best effort: the queue's bound holds anyway
    socket.set_option(
        asio::socket_base::send_buffer_size(static_cast<int>(m.options.socket_send_buffer_bytes)),
        ignored);
  });
  m.server.set_open_handler([&m](Hdl hdl) { m.on_open(hdl); });
  m.server.set_close_handler([&m](Hdl hdl) { m.on_close(hdl); });
  m.server.set_fail_handler([&m](Hdl hdl) { m.on_close(hdl); });
  m.server.set_message_handler(
      [&m](Hdl hdl, const Server::message_ptr& message) { m.on_message(hdl, message); });
  websocketpp::lib::error_code ec;
  m.server.listen(m.options.host, std::to_string(m.options.port), ec);
  if (!ec) m.server.start_accept(ec);
  if (ec) {
    throw InputError("--foxglove: " + m.options.host + ":" + std::to_string(m.options.port) +
                     ": cannot listen: " + ec.message());
  }
  asio::error_code aec;
  m.port = m.server.get_local_endpoint(aec).port();
  m.running = true;
  m.thread = std::thread([&m] {
    m.server.run();
    m.running = false;
  });
}

FoxgloveServer::~FoxgloveServer() { stop(); }

int FoxgloveServer::port() const { return impl_->port; }

void FoxgloveServer::publish(const ChannelSpec& spec, std::uint64_t log_time_ns,
                             const std::string& data) {
  std::uint32_t id = 0;
  bool is_new = false;
  {
    std::lock_guard lock(impl_->queue_mutex);
    auto found = impl_->channel_ids.find(spec.topic);
    is_new = found == impl_->channel_ids.end();
    if (is_new) {
      found = impl_->channel_ids
                  .emplace(spec.topic, static_cast<std::uint32_t>(impl_->channel_ids.size() + 1))
                  .first;
    }
    id = found->second;
  }
  if (is_new) impl_->push({Impl::Event::Kind::kAdvertise, id, 0, {}, spec});
  impl_->push({Impl::Event::Kind::kMessage, id, log_time_ns, data, {}});
}

void FoxgloveServer::publish_time(std::uint64_t time_ns) {
  impl_->push({Impl::Event::Kind::kTime, 0, time_ns, {}, {}});
}

void FoxgloveServer::stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  asio::post(m.server.get_io_service(), [&m] {
    websocketpp::lib::error_code ec;
    m.server.stop_listening(ec);
    for (auto& [hdl, c] : m.clients)
      c.connection->close(websocketpp::close::status::going_away, "dashboard exiting", ec);
  });
  // A client that does not read never completes the closing handshake: bounded wait.
  for (int i = 0; i < 100 && m.running; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  m.server.stop();
  m.thread.join();
}

std::vector<FoxgloveClientStats> FoxgloveServer::client_stats() const {
  std::lock_guard lock(impl_->stats_mutex);
  return impl_->stats;
}

std::uint64_t FoxgloveServer::queue_dropped() const {
  std::lock_guard lock(impl_->queue_mutex);
  return impl_->queue_dropped;
}

}  // namespace tcf::dash
