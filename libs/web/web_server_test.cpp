#include "web/web_server.h"

#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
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

http::response<http::string_body> get(int port, const std::string& target) {
  net::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect({net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  http::request<http::string_body> request{http::verb::get, target, 11};
  request.set(http::field::host, "localhost");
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

}  // namespace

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
  std::vector<std::string> got;
  for (int i = 0; i < 500 && got.empty(); ++i) {
    got = server.takeIncoming();
    if (got.empty()) usleep(2000);  // the server thread has not read it yet
  }
  REQUIRE(got.size() == 1);
  CHECK(got[0] == "{\"goal\":1}");
  CHECK(server.stats().clients == 1);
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
  // The server finishes its side of each close asynchronously.
  for (int i = 0; i < 1000 && server.stats().clients_dropped_on_error < 2; ++i) usleep(2000);
  CHECK(server.stats().clients_dropped_on_error == 2);
  CHECK(server.stats().clients == 1);
}

TEST_CASE("many connect and disconnect cycles leave no client behind") {
  WebServer server(testOptions());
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
