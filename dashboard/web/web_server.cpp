#include "dashboard/web/web_server.hpp"

#include <httplib.h>

#include <chrono>

#include "common/core/error.hpp"
#include "dashboard/web/web_assets.hpp"

namespace tcf::dash {

const WebAsset* find_asset(const std::string& name) {
  for (const WebAsset& a : web_assets()) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

std::string inline_json(const std::string& page, const std::string& placeholder,
                        const std::string& id, const std::string& json_text) {
  const auto at = page.find(placeholder);
  if (at == std::string::npos) return page;
  // "</" cannot appear inside a <script> element; "<\/" is the same JSON string.
  std::string safe;
  safe.reserve(json_text.size());
  for (std::size_t i = 0; i < json_text.size(); ++i) {
    safe += json_text[i];
    if (json_text[i] == '<' && i + 1 < json_text.size() && json_text[i + 1] == '/') safe += '\\';
  }
  return page.substr(0, at) + "<script id=\"" + id + "\" type=\"application/json\">" + safe +
         "</script>" + page.substr(at + placeholder.size());
}

std::string inline_snapshot(const std::string& page, const std::string& snapshot_json) {
  return inline_json(page, "<!--TCF_SNAPSHOT-->", "initial-snapshot", snapshot_json);
}

const char* mime_type(const std::string& name) {
  const auto ends_with = [&](const char* ext) {
    const std::string e(ext);
    return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".html")) return "text/html; charset=utf-8";
  if (ends_with(".js")) return "text/javascript; charset=utf-8";
  if (ends_with(".css")) return "text/css; charset=utf-8";
  if (ends_with(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

WebServer::WebServer(const HttpAddress& address) : server_(std::make_unique<httplib::Server>()) {
  if (address.host != "127.0.0.1") throw InputError("--http: the dashboard binds 127.0.0.1 only");
  // SO_REUSEADDR only: httplib's default also sets SO_REUSEPORT, which would let a second
  // server bind the same port and silently take half of the connections.
  server_->set_socket_options([](int sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  install_routes();
  if (address.port == 0) {
    port_ = server_->bind_to_any_port("127.0.0.1");
  } else {
    port_ = server_->bind_to_port("127.0.0.1", address.port) ? address.port : -1;
  }
  if (port_ <= 0) {
    throw InputError("--http: cannot bind 127.0.0.1:" + std::to_string(address.port) +
                     " (port in use?)");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  // stop() is a no-op until the accept loop runs: wait for it, so stopping never races.
  for (int i = 0; i < 5000 && !server_->is_running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

WebServer::~WebServer() { stop(); }

std::string WebServer::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

void WebServer::publish(std::string frame_json, bool full) {
  {
    std::lock_guard lock(mutex_);
    ++sequence_;
    if (full) frames_.clear();
    frames_.emplace_back(sequence_, std::move(frame_json));
  }
  changed_.notify_all();
}

void WebServer::set_environment(std::string environment_json) {
  std::lock_guard lock(mutex_);
  environment_ = std::move(environment_json);
}

long WebServer::published() const {
  std::lock_guard lock(mutex_);
  return sequence_;
}

void WebServer::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && !thread_.joinable()) return;
    stopping_ = true;
  }
  changed_.notify_all();
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

void WebServer::install_routes() {
  auto serve_asset = [](const std::string& name) {
    return [name](const httplib::Request&, httplib::Response& res) {
      const WebAsset* asset = find_asset(name);
      if (asset == nullptr) {
        res.status = 404;
        return;
      }
      res.set_content(reinterpret_cast<const char*>(asset->data), asset->size, mime_type(name));
      res.set_header("Cache-Control", "no-store");
    };
  };
  // The page, with the current snapshot inlined so the map is drawn while it loads.
  auto serve_page = [this](const httplib::Request&, httplib::Response& res) {
    const WebAsset* asset = find_asset("index.html");
    std::string page(reinterpret_cast<const char*>(asset->data), asset->size);
    std::string snapshot, environment;
    {
      std::lock_guard lock(mutex_);
      snapshot = frames_.front().second;
      environment = environment_;
    }
    // The environment too, so the page draws the site at load without a second request.
    page = inline_json(page, "<!--TCF_ENVIRONMENT-->", "environment", environment);
    res.set_content(inline_snapshot(page, snapshot), mime_type("index.html"));
    res.set_header("Cache-Control", "no-store");
  };
  server_->Get("/", serve_page);
  server_->Get("/index.html", serve_page);
  server_->Get("/map.js", serve_asset("map.js"));
  server_->Get("/environment.js", serve_asset("environment.js"));
  server_->Get("/dashboard.js", serve_asset("dashboard.js"));
  server_->Get("/dashboard.css", serve_asset("dashboard.css"));
  server_->Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(mutex_);
    res.set_content(frames_.front().second, "application/json");
    res.set_header("Cache-Control", "no-store");
  });
  server_->Get("/api/environment", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard lock(mutex_);
    res.set_content(environment_, "application/json");
    res.set_header("Cache-Control", "no-store");
  });
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    // Each stream remembers the last sequence number it sent; one that missed a full frame
    // (or a new one, -1) restarts from the latest full frame.
    auto sent = std::make_shared<long>(-1);
    res.set_chunked_content_provider(
        "text/event-stream", [this, sent](std::size_t, httplib::DataSink& sink) {
          std::string data;
          {
            std::unique_lock lock(mutex_);
            changed_.wait_for(lock, std::chrono::seconds(1),
                              [&] { return stopping_ || sequence_ != *sent; });
            if (stopping_) return false;
            const bool restart = *sent < frames_.front().first;
            for (const auto& [seq, frame] : frames_) {
              if (restart || seq > *sent) data += "data: " + frame + "\n\n";
            }
            *sent = sequence_;
          }
          // A comment line keeps the stream alive and detects closed pages.
          if (data.empty()) data = ": keep-alive\n\n";
          return sink.write(data.data(), data.size());
        });
  });
}

}  // namespace tcf::dash
