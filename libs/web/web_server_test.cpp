#include "web/web_server.h"

#include <sys/resource.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "testing/catch.h"

namespace cairn::web {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = net::ip::tcp;

std::string staticDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_web_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "index.html") << "<html>cairn</html>";
  std::ofstream(dir / "lib.js") << "var x = 1;";
  return dir.string();
}

http::response<http::string_body> get(int port, const std::string& target, const std::string& host = "localhost") {
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  http::request<http::string_body> request{http::verb::get, target, 11};
  request.set(http::field::host, host);
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return response;
}

WebServerOptions testOptions() {
  WebServerOptions o;
  o.port = 0;
  o.static_dir = staticDir();
  o.aliases["/vendor/x.js"] = o.static_dir + "/lib.js";
  return o;
}

// The HTTP status of a WebSocket upgrade with this Origin ("" for none), target and Host
// (beast's client does not report the status of a refused upgrade).
int upgradeStatus(int port, const std::string& origin, const std::string& target = "/ws",
                  const std::string& host = "localhost") {
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  http::request<http::string_body> request{http::verb::get, target, 11};
  request.set(http::field::host, host + ":" + std::to_string(port));
  request.set(http::field::upgrade, "websocket");
  request.set(http::field::connection, "Upgrade");
  request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  request.set(http::field::sec_websocket_version, "13");
  if (!origin.empty()) request.set(http::field::origin, origin);
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::response_parser<http::string_body> parser;
  parser.skip(true);  // a 101 has no body to wait for
  http::read_header(socket, buffer, parser);
  return parser.get().result_int();
}

// A connected WebSocket client.
struct Client {
  net::io_context ioc;
  beast::websocket::stream<tcp::socket> ws{ioc};
  explicit Client(int port, const std::string& target = "/ws") {
    ws.next_layer().connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
    ws.handshake("localhost:" + std::to_string(port), target);
  }
};

std::vector<Incoming> waitForIncoming(WebServer& server, size_t n) {
  std::vector<Incoming> got;
  for (int i = 0; i < 1000 && got.size() < n; ++i) {
    for (auto& m : server.takeIncoming()) got.push_back(std::move(m));
    if (got.size() < n) usleep(2000);
  }
  return got;
}

}  // namespace

TEST_CASE("tokens compare equal only when equal, whatever the lengths") {
  CHECK(constantTimeEquals("s3cret", "s3cret"));
  CHECK_FALSE(constantTimeEquals("s3cret", "s3creT"));
  CHECK_FALSE(constantTimeEquals("s3cret", "s3cret!"));
  CHECK_FALSE(constantTimeEquals("", "x"));
  CHECK(constantTimeEquals("", ""));
}

TEST_CASE("requests naming a host that is not allowed are refused (DNS rebinding)") {
  WebServerOptions o = testOptions();
  o.allowed_hosts = {"127.0.0.1", "localhost", "[::1]"};
  WebServer server(o);
  server.start();
  CHECK(get(server.port(), "/", "localhost:" + std::to_string(server.port())).result() == http::status::ok);
  CHECK(get(server.port(), "/", "[::1]:" + std::to_string(server.port())).result() == http::status::ok);
  CHECK(get(server.port(), "/", "evil.example:" + std::to_string(server.port())).result() == http::status::forbidden);
  CHECK(upgradeStatus(server.port(), "", "/ws", "evil.example") == 403);
  CHECK(upgradeStatus(server.port(), "", "/ws", "localhost") == 101);
  CHECK(server.stats().rejected_host == 2);
}

TEST_CASE("a WebSocket from another site's page is refused, and the page's own origin and non-browsers connect") {
  WebServerOptions o = testOptions();
  o.allowed_origins = {"http://laptop:9000"};
  WebServer server(o);
  server.start();
  const std::string self = "http://localhost:" + std::to_string(server.port());
  CHECK(upgradeStatus(server.port(), "http://evil.example") == 403);
  CHECK(upgradeStatus(server.port(), "null") == 403);
  CHECK(upgradeStatus(server.port(), self) == 101);
  CHECK(upgradeStatus(server.port(), "http://laptop:9000") == 101);
  CHECK(upgradeStatus(server.port(), "") == 101);
  CHECK(server.stats().rejected_origin == 2);
}

TEST_CASE("only sessions that carry the token are authorised, and the stream can require it") {
  WebServerOptions o = testOptions();
  o.token = "s3cret";
  WebServer server(o);
  server.start();
  Client without(server.port()), wrong(server.port(), "/ws?token=guess"), right(server.port(), "/ws?x=1&token=s3cret");
  for (auto* c : {&without, &wrong, &right}) {
    c->ws.text(true);
    c->ws.write(net::buffer(std::string(c == &right ? "right" : "other")));
  }
  const auto got = waitForIncoming(server, 3);
  REQUIRE(got.size() == 3);
  for (const Incoming& m : got) CHECK(m.authorized == (m.text == "right"));

  o.stream_needs_token = true;
  WebServer gated(o);
  gated.start();
  CHECK(upgradeStatus(gated.port(), "") == 401);
  CHECK(upgradeStatus(gated.port(), "", "/ws?token=s3cre") == 401);
  CHECK(upgradeStatus(gated.port(), "", "/ws?token=s3cret") == 101);
  CHECK(gated.stats().rejected_token == 2);
}

TEST_CASE("more clients than max_clients are refused") {
  WebServerOptions o = testOptions();
  o.max_clients = 2;
  WebServer server(o);
  server.start();
  Client a(server.port()), b(server.port());
  for (int i = 0; i < 500 && server.stats().clients < 2; ++i) usleep(2000);  // both sessions registered
  CHECK(upgradeStatus(server.port(), "") == 503);
}

TEST_CASE("a WebSocket peer that stops answering is dropped after the idle timeout") {
  WebServerOptions o = testOptions();
  o.idle_timeout_s = 0.4;
  WebServer server(o);
  server.start();
  Client silent(server.port());  // never reads, so never answers the server's pings
  for (int i = 0; i < 2500 && server.stats().idle_timeouts == 0; ++i) usleep(2000);
  CHECK(server.stats().idle_timeouts == 1);
  for (int i = 0; i < 500 && server.stats().clients > 0; ++i) usleep(2000);
  CHECK(server.stats().clients == 0);
}

TEST_CASE("the server accepts again after running out of file descriptors") {
  WebServer server(testOptions());
  server.start();
  rlimit original{};
  REQUIRE(getrlimit(RLIMIT_NOFILE, &original) == 0);
  // Room for a few more descriptors only, then use them up with clients.
  const int open_now = [] {
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) n += entry.is_symlink() ? 1 : 0;
    return n;
  }();
  rlimit low = original;
  low.rlim_cur = static_cast<rlim_t>(open_now + 6);
  REQUIRE(setrlimit(RLIMIT_NOFILE, &low) == 0);
  net::io_context ioc;
  std::vector<std::unique_ptr<tcp::socket>> clients;
  for (int i = 0; i < 20; ++i) {
    auto socket = std::make_unique<tcp::socket>(ioc);
    beast::error_code ec;
    socket->connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(server.port())}, ec);
    if (ec) break;
    clients.push_back(std::move(socket));
  }
  for (int i = 0; i < 1000 && server.stats().accept_errors == 0; ++i) usleep(2000);
  CHECK(server.stats().accept_errors > 0);
  clients.clear();
  REQUIRE(setrlimit(RLIMIT_NOFILE, &original) == 0);
  CHECK(get(server.port(), "/").result() == http::status::ok);
}

TEST_CASE("static files, aliases and errors over HTTP") {
  WebServer server(testOptions());
  server.start();
  CHECK(get(server.port(), "/").body() == "<html>cairn</html>");
  const auto js = get(server.port(), "/vendor/x.js");
  CHECK(js.body() == "var x = 1;");
  CHECK(js[http::field::content_type] == "text/javascript; charset=utf-8");
  CHECK(get(server.port(), "/missing.html").result() == http::status::not_found);
  CHECK(get(server.port(), "/../etc/passwd").result() == http::status::bad_request);
  CHECK(server.stats().http_errors == 2);
}

TEST_CASE("websocket clients get sticky frames, broadcasts, and can send") {
  WebServer server(testOptions());
  server.start();
  server.setSticky("map", "MAP");
  net::io_context ioc;
  beast::websocket::stream<tcp::socket> ws(ioc);
  ws.next_layer().connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(server.port())});
  ws.handshake("localhost", "/ws");
  beast::flat_buffer buffer;
  ws.read(buffer);
  CHECK(beast::buffers_to_string(buffer.data()) == "MAP");
  buffer.consume(buffer.size());
  server.broadcast("SCAN");
  ws.read(buffer);
  CHECK(beast::buffers_to_string(buffer.data()) == "SCAN");
  ws.text(true);
  ws.write(net::buffer(std::string("{\"goal\":1}")));
  std::vector<Incoming> got;
  for (int i = 0; i < 500 && got.empty(); ++i) {
    got = server.takeIncoming();
    if (got.empty()) usleep(2000);  // the server thread has not read it yet
  }
  REQUIRE(got.size() == 1);
  CHECK(got[0].text == "{\"goal\":1}");
  CHECK_FALSE(got[0].authorized);  // no token configured: nobody is
  CHECK(server.stats().clients == 1);
}

TEST_CASE("rooms keep their own broadcasts and sticky frames, and sessions are named in messages and events") {
  WebServer server(testOptions());
  server.start();
  server.setSticky("map", "LIVE MAP");
  server.setSticky("map", "LOG MAP", "log");
  Client a(server.port()), b(server.port());
  beast::flat_buffer buffer;
  const auto next = [&buffer](Client& c) {
    buffer.consume(buffer.size());
    c.ws.read(buffer);
    return beast::buffers_to_string(buffer.data());
  };
  CHECK(next(a) == "LIVE MAP");
  CHECK(next(b) == "LIVE MAP");
  std::vector<SessionEvent> opened;
  for (int i = 0; i < 500 && opened.size() < 2; ++i) {
    for (const auto& e : server.takeSessionEvents()) opened.push_back(e);
    if (opened.size() < 2) usleep(2000);
  }
  REQUIRE(opened.size() == 2);
  CHECK(opened[0].opened);
  CHECK(opened[0].session != opened[1].session);
  // Which session is b? The one that sends "from b".
  b.ws.text(true);
  b.ws.write(net::buffer(std::string("from b")));
  const auto got = waitForIncoming(server, 1);
  REQUIRE(got.size() == 1);
  const uint64_t session_b = got[0].session;
  CHECK((session_b == opened[0].session || session_b == opened[1].session));
  server.sendTo(session_b, "RESET");
  server.joinRoom(session_b, "log");
  CHECK(next(b) == "RESET");
  CHECK(next(b) == "LOG MAP");
  server.broadcast("LIVE SCAN");
  server.broadcast("LOG SCAN", "log");
  CHECK(next(a) == "LIVE SCAN");
  CHECK(next(b) == "LOG SCAN");
  server.clearRoom("log");
  server.joinRoom(session_b, "log");  // nothing sticky left there
  server.joinRoom(session_b, "");
  CHECK(next(b) == "LIVE MAP");
  b.ws.close(beast::websocket::close_code::normal);
  std::vector<SessionEvent> closed;
  for (int i = 0; i < 500 && closed.empty(); ++i) {
    closed = server.takeSessionEvents();
    if (closed.empty()) usleep(2000);
  }
  REQUIRE(closed.size() == 1);
  CHECK_FALSE(closed[0].opened);
  CHECK(closed[0].session == session_b);
}

TEST_CASE("an oversized or garbage frame closes that client only") {
  WebServerOptions o = testOptions();
  o.max_message_bytes = 1024;
  WebServer server(o);
  server.start();
  net::io_context ioc;
  const tcp::endpoint endpoint{net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(server.port())};
  beast::websocket::stream<tcp::socket> good(ioc), big(ioc);
  good.next_layer().connect(endpoint);
  good.handshake("localhost", "/ws");
  big.next_layer().connect(endpoint);
  big.handshake("localhost", "/ws");
  big.write(net::buffer(std::string(4096, 'x')));
  beast::flat_buffer buffer;
  beast::error_code ec;
  big.read(buffer, ec);  // the server closes it
  CHECK(ec);
  // Raw garbage after an upgrade is not a WebSocket frame either.
  tcp::socket raw(ioc);
  raw.connect(endpoint);
  const std::string upgrade =
      "GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  net::write(raw, net::buffer(upgrade));
  char reply[512];
  raw.read_some(net::buffer(reply));
  // A complete, masked frame with the reserved opcode 3.
  const char frame[] = {'\x83', '\x84', 1, 2, 3, 4, 'a', 'b', 'c', 'd'};
  net::write(raw, net::buffer(frame, sizeof frame));
  while (!ec) raw.read_some(net::buffer(reply), ec);  // the server's close frame, then its FIN
  CHECK(ec);
  raw.close();
  server.broadcast("still here");
  good.read(buffer);
  CHECK(beast::buffers_to_string(buffer.data()) == "still here");
  // The server finishes its side of each close asynchronously: the drop is counted before
  // the client leaves the table, so wait for both (up to 20 s on a loaded machine).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline &&
         (server.stats().clients_dropped_on_error < 2 || server.stats().clients != 1)) {
    usleep(2000);
  }
  CHECK(server.stats().clients_dropped_on_error == 2);
  CHECK(server.stats().clients == 1);
}

TEST_CASE("many connect and disconnect cycles leave no client behind") {
  WebServerOptions o = testOptions();
  o.max_clients = 1000;  // the vanished ones are noticed asynchronously
  WebServer server(o);
  server.start();
  net::io_context ioc;
  for (int i = 0; i < 100; ++i) {
    beast::websocket::stream<tcp::socket> ws(ioc);
    ws.next_layer().connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(server.port())});
    ws.handshake("localhost", "/ws");
    if (i % 2) ws.close(beast::websocket::close_code::normal);  // half close politely, half just vanish
  }
  for (int i = 0; i < 500 && server.stats().clients > 0; ++i) usleep(2000);  // the server notices asynchronously
  CHECK(server.stats().clients == 0);
  CHECK(get(server.port(), "/").result() == http::status::ok);
}

TEST_CASE("a port in use is a clear error") {
  WebServer first(testOptions());
  first.start();
  WebServerOptions o = testOptions();
  o.port = first.port();
  WebServer second(o);
  CHECK_THROWS_WITH(second.start(), Catch::Contains("cannot listen on 127.0.0.1:" + std::to_string(first.port())));
}

}  // namespace cairn::web
