// Who may act on cairn-dashboard: only sessions that carry the token, on loopback too;
// pages of other sites cannot connect at all (Origin), nor through a rebound DNS name
// (Host); a generated token goes to a file only its owner can read, never to the log.

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/pm_sheriff_command_t.hpp"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;
namespace net = boost::asio;
namespace websocket = boost::beast::websocket;
namespace http = boost::beast::http;

struct Dashboard {
  std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 23) % 20000) + "?ttl=0";
  int port = 30000 + (getpid() + 7) % 20000;
  std::string dir = testing::tempPath("dashboard_token", "dir");
  std::string config = dir + "/dashboard.yaml";
  std::string log = dir + "/dashboard.log";
  bus::LcmBus bus{url};
  int goals = 0, sheriff = 0;
  std::unique_ptr<testing::ChildProcess> process;

  explicit Dashboard(const std::string& extra) {
    std::filesystem::create_directories(dir);
    std::ofstream(config) << "extends: " << testing::sourceDir() << "/configs/dashboard.yaml\n"
                          << "static_dir: " << testing::sourceDir() << "/processes/dashboard/web\n"
                          << "token_file: " << dir << "/token\n"
                          << extra;
    bus.subscribe<cairn::goal_t>("GOAL", [this](const cairn::goal_t&) { ++goals; });
    bus.subscribe<cairn::pm_sheriff_command_t>("PM_SHERIFF_COMMAND", [this](const cairn::pm_sheriff_command_t&) { ++sheriff; });
    unsetenv("CAIRN_DASHBOARD_TOKEN");
    process = std::make_unique<testing::ChildProcess>(
        std::vector<std::string>{testing::binDir() + "/cairn-dashboard", "--config", config, "--port", std::to_string(port),
                                 "--lcm-url", url},
        log);
  }
  ~Dashboard() { std::filesystem::remove_all(dir); }

  // The HTTP status of a WebSocket upgrade with this target, Host and Origin ("" for none);
  // on 101, `ws` is connected by the same request (beast's client does not report the
  // status of a refused upgrade).
  int open(websocket::stream<net::ip::tcp::socket>& ws, const std::string& target, const std::string& origin = "",
           const std::string& host = "127.0.0.1") {
    const net::ip::tcp::endpoint endpoint{net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)};
    net::ip::tcp::socket probe(ws.get_executor());
    // The dashboard may still be starting.
    REQUIRE(testing::waitUntil([&] {
      boost::system::error_code ec;
      probe.close(ec);
      probe.connect(endpoint, ec);
      return !ec;
    }, [&] { bus.handle(20); }, 10s));
    http::request<http::string_body> request{http::verb::get, target, 11};
    request.set(http::field::host, host + ":" + std::to_string(port));
    request.set(http::field::upgrade, "websocket");
    request.set(http::field::connection, "Upgrade");
    request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
    request.set(http::field::sec_websocket_version, "13");
    if (!origin.empty()) request.set(http::field::origin, origin);
    http::write(probe, request);
    boost::beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.skip(true);
    http::read_header(probe, buffer, parser);
    const int status = parser.get().result_int();
    if (status != 101) return status;
    probe.close();
    ws.next_layer().connect(endpoint);
    ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) {
      if (!origin.empty()) r.set(http::field::origin, origin);
    }));
    ws.handshake(host + ":" + std::to_string(port), target);
    ws.text(true);
    return status;
  }

  void stop() {
    process->signal(SIGINT);
    CHECK(process->waitFor(5s).value_or(-1) == 0);
  }
};

const std::string kGoal = R"({"type":"goal","x_m":1,"y_m":2})";
const std::string kStopAll = R"({"type":"sheriff","command":"stop all"})";

}  // namespace

TEST_CASE("dashboard actions need the token, on loopback too, and other sites cannot connect") {
  Dashboard d("token: s3cret\n");
  net::io_context ioc;
  websocket::stream<net::ip::tcp::socket> none(ioc), wrong(ioc), evil(ioc), rebound(ioc), right(ioc);
  REQUIRE(d.open(none, "/ws") == 101);  // the live view is open on loopback
  REQUIRE(d.open(wrong, "/ws?token=s3crex") == 101);
  CHECK(d.open(evil, "/ws?token=s3cret", "http://evil.example") == 403);          // cross-site page
  CHECK(d.open(rebound, "/ws?token=s3cret", "", "evil.example") == 403);          // DNS rebinding
  for (auto* ws : {&none, &wrong}) {
    ws->write(net::buffer(kGoal));
    ws->write(net::buffer(kStopAll));
    ws->write(net::buffer(std::string(R"({"type":"goal","x_m":1,"y_m":2,"token":"s3cret"})")));  // in the message: no
  }
  // Neither session above may act; this one must.
  REQUIRE(d.open(right, "/ws?token=s3cret", "http://127.0.0.1:" + std::to_string(d.port)) == 101);
  right.write(net::buffer(kGoal));
  right.write(net::buffer(kStopAll));
  REQUIRE(testing::waitUntil([&] { return d.goals > 0 && d.sheriff > 0; }, [&] { d.bus.handle(20); }, 10s));
  // Give a wrongly accepted request the same time to show up.
  testing::waitUntil([&] { return d.goals > 1; }, [&] { d.bus.handle(20); }, 1s);
  CHECK(d.goals == 1);
  CHECK(d.sheriff == 1);
  d.stop();
}

TEST_CASE("without a configured token the dashboard makes one, keeps it in an owner-only file and out of its log") {
  Dashboard d("");
  net::io_context ioc;
  websocket::stream<net::ip::tcp::socket> none(ioc), right(ioc);
  REQUIRE(d.open(none, "/ws") == 101);
  const std::string file = d.dir + "/token";
  REQUIRE(std::filesystem::exists(file));
  struct stat st{};
  REQUIRE(stat(file.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  std::string token;
  std::ifstream(file) >> token;
  CHECK(token.size() == 32);
  none.write(net::buffer(kGoal));
  REQUIRE(d.open(right, "/ws?token=" + token) == 101);
  right.write(net::buffer(kGoal));
  REQUIRE(testing::waitUntil([&] { return d.goals > 0; }, [&] { d.bus.handle(20); }, 10s));
  testing::waitUntil([&] { return d.goals > 1; }, [&] { d.bus.handle(20); }, 1s);
  CHECK(d.goals == 1);
  d.stop();
  std::stringstream log;
  log << std::ifstream(d.log).rdbuf();
  CHECK(log.str().find(token) == std::string::npos);
  CHECK(log.str().find("control needs ?token=") != std::string::npos);
}

TEST_CASE("bound beyond loopback, the live view needs the token too") {
  Dashboard d("bind_address: 0.0.0.0\ntoken: s3cret\n");
  net::io_context ioc;
  websocket::stream<net::ip::tcp::socket> none(ioc), right(ioc);
  CHECK(d.open(none, "/ws", "", "robot.local") == 401);
  CHECK(d.open(right, "/ws?token=s3cret", "http://robot.local:" + std::to_string(d.port), "robot.local") == 101);
  d.stop();
}

TEST_CASE("a page with a missing file is refused at start, not served as a page that says connected") {
  namespace fs = std::filesystem;
  const std::string dir = testing::tempPath("dashboard_assets", "dir");
  fs::remove_all(dir);
  // The page's own files, all but the vendored msgpack script.
  fs::create_directories(dir + "/web/vendor");
  for (const char* file : {"index.html", "app.js", "style.css"}) {
    fs::copy_file(testing::sourceDir() + "/processes/dashboard/web/" + file, dir + "/web/" + file);
  }
  std::ofstream(dir + "/dashboard.yaml") << "extends: " << testing::sourceDir() << "/configs/dashboard.yaml\n"
                                         << "static_dir: " << dir << "/web\n"
                                         << "token: t\n";
  const std::string log = dir + "/dashboard.log";
  const int code = testing::runToEnd({testing::binDir() + "/cairn-dashboard", "--config", dir + "/dashboard.yaml", "--port", "0",
                                      "--lcm-url", "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 29) % 20000) + "?ttl=0"},
                                     log, 20s);
  std::stringstream text;
  text << std::ifstream(log).rdbuf();
  CHECK(code == 2);  // a configuration error: procman does not restart it
  CHECK(text.str().find("vendor/msgpack.min.js") != std::string::npos);
  fs::remove_all(dir);
}

}  // namespace cairn
