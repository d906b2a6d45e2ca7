// With a token configured, cairn-dashboard acts only on requests that carry it.

#include <signal.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdio>
#include <fstream>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {

using namespace std::chrono_literals;

TEST_CASE("dashboard actions need the configured token") {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 23) % 20000) + "?ttl=0";
  const int port = 30000 + (getpid() + 7) % 20000;
  const std::string config = "/tmp/cairn_dashboard_token_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(config) << "extends: " << testing::sourceDir() << "/configs/dashboard.yaml\ntoken: s3cret\n"
                        << "static_dir: " << testing::sourceDir() << "/processes/dashboard/web\n";
  bus::LcmBus bus(url);
  int goals = 0;
  bus.subscribe<cairn::goal_t>("GOAL", [&](const cairn::goal_t&) { ++goals; });
  testing::ChildProcess dashboard({testing::binDir() + "/cairn-dashboard", "--config", config, "--port",
                                   std::to_string(port), "--lcm-url", url},
                                  config + ".log");

  namespace net = boost::asio;
  namespace websocket = boost::beast::websocket;
  net::io_context ioc;
  websocket::stream<net::ip::tcp::socket> ws(ioc);
  const net::ip::tcp::endpoint endpoint{net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)};
  // The dashboard may still be starting.
  REQUIRE(testing::waitUntil([&] {
    boost::system::error_code ec;
    ws.next_layer().close(ec);
    ws.next_layer().connect(endpoint, ec);
    return !ec;
  }, [&] { bus.handle(20); }, 10s));
  ws.handshake("localhost", "/ws");
  ws.text(true);
  for (const char* request : {R"({"type":"goal","x_m":1,"y_m":2})", R"({"type":"goal","x_m":1,"y_m":2,"token":"guess"})"}) {
    ws.write(net::buffer(std::string(request)));
  }
  // Neither request above may act; this one must.
  ws.write(net::buffer(std::string(R"({"type":"goal","x_m":1,"y_m":2,"token":"s3cret"})")));
  REQUIRE(testing::waitUntil([&] { return goals > 0; }, [&] { bus.handle(20); }, 10s));
  // Give a wrongly accepted request the same time to show up.
  testing::waitUntil([&] { return goals > 1; }, [&] { bus.handle(20); }, 1s);
  CHECK(goals == 1);
  dashboard.signal(SIGINT);
  CHECK(dashboard.waitFor(5s).value_or(-1) == 0);
  std::remove(config.c_str());
}

}  // namespace cairn
