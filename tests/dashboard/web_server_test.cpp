// Web view: the page, its assets, the snapshot and the event stream over HTTP, served on
// 127.0.0.1 only.
#include "dashboard/web/web_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>
#include <sstream>

#include "common/core/error.hpp"
#include "dashboard/web/http_address.hpp"
#include "dashboard/web/web_assets.hpp"

namespace tcf::dash {
namespace {

TEST(HttpAddress, AcceptsLoopbackOnly) {
  EXPECT_EQ(parse_http_address("127.0.0.1:8080").port, 8080);
  EXPECT_EQ(parse_http_address("9000").port, 9000);
  EXPECT_EQ(parse_http_address(":0").port, 0);
  EXPECT_EQ(parse_http_address("127.0.0.1:0").host, "127.0.0.1");
  try {
    parse_http_address("0.0.0.0:8080");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--http: '0.0.0.0:8080': the dashboard binds 127.0.0.1 only (got host '0.0.0.0')");
  }
  try {
    parse_http_address("0.0.0.0:8765", "--foxglove");  // dashboard --foxglove's address
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "--foxglove: '0.0.0.0:8765': the dashboard binds 127.0.0.1 only (got host '0.0.0.0')");
  }
  EXPECT_THROW(parse_http_address("localhost:80"), InputError);
  EXPECT_THROW(parse_http_address("127.0.0.1:70000"), InputError);
  EXPECT_THROW(parse_http_address("127.0.0.1:x"), InputError);
}

TEST(WebAssets, PageScriptAndStyleAreCompiledIn) {
  ASSERT_NE(find_asset("index.html"), nullptr);
  ASSERT_NE(find_asset("dashboard.js"), nullptr);
  ASSERT_NE(find_asset("dashboard.css"), nullptr);
  // Self-contained (no CDN): the only absolute URL in any asset is the SVG namespace name.
  for (const WebAsset& asset : web_assets()) {
    std::string text(reinterpret_cast<const char*>(asset.data), asset.size);
    for (std::size_t at = text.find("//www.w3.org/2000/svg"); at != std::string::npos;
         at = text.find("//www.w3.org/2000/svg")) {
      text.erase(at, 21);
    }
    EXPECT_EQ(text.find("http://"), std::string::npos) << asset.name;
    EXPECT_EQ(text.find("https://"), std::string::npos) << asset.name;
    EXPECT_EQ(text.find("//cdn"), std::string::npos) << asset.name;
  }
  const WebAsset* page = find_asset("index.html");
  const std::string html(reinterpret_cast<const char*>(page->data), page->size);
  EXPECT_NE(html.find("<!--TCF_SNAPSHOT-->"), std::string::npos);
  EXPECT_STREQ(mime_type("a.js"), "text/javascript; charset=utf-8");
}

TEST(WebAssets, InlinedSnapshotCannotCloseTheScriptElement) {
  const std::string page = inline_snapshot("a<!--TCF_SNAPSHOT-->b", R"({"x":"</script>"})");
  EXPECT_EQ(page,
            "a<script id=\"initial-snapshot\" type=\"application/json\">{\"x\":\"<\\/script>\"}"
            "</script>b");
}

/// Local address of the listening TCP socket on `port` from /proc/net/tcp ("0100007F" is
/// 127.0.0.1), or "" if none.
std::string listening_address(int port) {
  std::ifstream tcp("/proc/net/tcp");
  std::string line;
  std::getline(tcp, line);  // header
  char port_hex[8];
  std::snprintf(port_hex, sizeof port_hex, "%04X", port);
  while (std::getline(tcp, line)) {
    std::istringstream in(line);
    std::string slot, local, remote, state;
    in >> slot >> local >> remote >> state;
    if (state == "0A" && local.substr(local.find(':') + 1) == port_hex) {
      return local.substr(0, local.find(':'));
    }
  }
  return "";
}

TEST(WebServer, ServesTheEnvironmentInlinedAndAtApiEnvironment) {
  WebServer server({"127.0.0.1", 0});
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(10, 0);
  auto empty = client.Get("/api/environment");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->body, R"({"obstacles":[],"map_cells":[],"bounds":null})");
  const std::string env = R"({"obstacles":[{"blocks":"all"}],"map_cells":[[0,0,1,1]]})";
  server.set_environment(env);
  auto api = client.Get("/api/environment");
  ASSERT_TRUE(api);
  EXPECT_EQ(api->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(api->body, env);
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find(R"(<script id="environment" type="application/json">)" + env),
            std::string::npos);
  auto script = client.Get("/environment.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_NE(script->body.find("function drawEnvironment(g)"), std::string::npos);
}

TEST(WebServer, ServesPageSnapshotAndEventsOnLoopback) {
  WebServer server({"127.0.0.1", 0});
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  EXPECT_EQ(listening_address(server.port()), "0100007F");
  server.publish(R"({"version":3,"map":{}})");

  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(10, 0);
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<canvas id=\"map\""), std::string::npos);
  EXPECT_NE(page->body.find(R"(type="application/json">{"version":3,"map":{}}</script>)"),
            std::string::npos);
  auto script = client.Get("/dashboard.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_NE(script->body.find("new EventSource('/events')"), std::string::npos);
  auto state = client.Get("/api/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->body, R"({"version":3,"map":{}})");
  auto missing = client.Get("/nope");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);

  // The event stream sends the current snapshot, then each new one.
  std::string received;
  std::thread publisher([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    server.publish(R"({"version":4})");
  });
  httplib::Client stream_client("127.0.0.1", server.port());
  stream_client.set_read_timeout(10, 0);
  auto events = stream_client.Get("/events", [&](const char* data, std::size_t n) {
    received.append(data, n);
    return received.find("\"version\":4") == std::string::npos;  // stop after the second
  });
  publisher.join();
  EXPECT_EQ(received.rfind("data: {\"version\":3,\"map\":{}}\n\n", 0), 0u) << received;
  EXPECT_NE(received.find("data: {\"version\":4}\n\n"), std::string::npos) << received;
  EXPECT_EQ(server.published(), 2);
  server.stop();
}

TEST(WebServer, ALatePageGetsTheLastFullFrameAndTheDeltasSince) {
  WebServer server({"127.0.0.1", 0});
  server.publish(R"({"version":1,"full":true})");
  server.publish(R"({"version":2,"full":false,"base":1})", false);
  server.publish(R"({"version":5,"full":true})");  // drops the frames before it
  server.publish(R"({"version":6,"full":false,"base":5})", false);
  server.publish(R"({"version":7,"full":false,"base":6})", false);
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(10, 0);
  auto state = client.Get("/api/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->body, R"({"version":5,"full":true})");  // the latest full frame
  std::string received;
  auto events = client.Get("/events", [&](const char* data, std::size_t n) {
    received.append(data, n);
    return received.find("\"version\":7") == std::string::npos;
  });
  EXPECT_EQ(received,
            "data: {\"version\":5,\"full\":true}\n\n"
            "data: {\"version\":6,\"full\":false,\"base\":5}\n\n"
            "data: {\"version\":7,\"full\":false,\"base\":6}\n\n");
  server.stop();
}

TEST(WebServer, PortInUseIsABadInput) {
  WebServer first({"127.0.0.1", 0});
  EXPECT_THROW(WebServer({"127.0.0.1", first.port()}), InputError);
}

}  // namespace
}  // namespace tcf::dash
