// A pseudo-terminal stands in for a device: bytes flow both ways, closing the master
// looks like an unplug, and the link reconnects with back-off to a new pty.

#include <unistd.h>

#include <filesystem>

#include "drivers/device_link.h"
#include "drivers/pseudo_terminal.h"
#include "testing/catch.h"

namespace cairn::drivers {
namespace {

std::string linkPath() {
  return (std::filesystem::temp_directory_path() / ("cairn_drivers_test_" + std::to_string(getpid()))).string();
}

// Polls the link until it reports `want` or 200 polls pass (the pty is local: fast).
DeviceLink::Event pollFor(DeviceLink& link, Utime& now, DeviceLink::Event want, std::vector<uint8_t>* bytes) {
  for (int i = 0; i < 200; ++i) {
    now += 10'000;
    const auto event = link.poll(now, bytes);
    if (event == want && (want != DeviceLink::Event::kNone || !bytes->empty())) return event;
    usleep(1000);
  }
  return DeviceLink::Event::kNone;
}

}  // namespace

TEST_CASE("back-off doubles up to its maximum and resets") {
  Backoff backoff(0.1, 0.5);
  CHECK(backoff.next() == 0.1);
  CHECK(backoff.next() == 0.2);
  CHECK(backoff.next() == 0.4);
  CHECK(backoff.next() == 0.5);
  backoff.reset();
  CHECK(backoff.next() == 0.1);
}

TEST_CASE("a device link talks to a pty and notices the unplug and reconnects") {
  const std::string path = linkPath();
  PseudoTerminal pty;
  pty.open(path);
  SerialLinkOptions options;
  options.device = path;
  options.reconnect_initial_s = 0.05;
  DeviceLink link(options);
  Utime now = 1'000'000;
  std::vector<uint8_t> bytes;
  REQUIRE(link.poll(now, &bytes) == DeviceLink::Event::kConnected);

  const std::vector<uint8_t> hello{0x00, 0x0D, 0x0A, 0x11, 0x13, 0xFF};  // bytes a cooked tty would eat
  REQUIRE(pty.write(hello.data(), hello.size()) == hello.size());
  pollFor(link, now, DeviceLink::Event::kNone, &bytes);
  CHECK(bytes == hello);
  REQUIRE(link.write({0xA5, 0x25}));
  uint8_t back[8] = {0};
  size_t n = 0;
  for (int i = 0; i < 100 && n == 0; ++i, usleep(1000)) n = pty.readSome(back, sizeof back);
  CHECK(n == 2);
  CHECK(back[0] == 0xA5);

  pty.close();
  CHECK(pollFor(link, now, DeviceLink::Event::kDisconnected, &bytes) == DeviceLink::Event::kDisconnected);
  CHECK_FALSE(link.connected());
  CHECK(link.describe().find("waiting for") == 0);
  pty.open(path);
  CHECK(pollFor(link, now, DeviceLink::Event::kConnected, &bytes) == DeviceLink::Event::kConnected);
  CHECK(link.connects() == 2);
  CHECK(link.disconnects() == 1);
  pty.close();
}

TEST_CASE("silence counts as a disconnect") {
  const std::string path = linkPath() + "_quiet";
  PseudoTerminal pty;
  pty.open(path);
  SerialLinkOptions options;
  options.device = path;
  options.no_data_timeout_s = 0.5;
  DeviceLink link(options);
  std::vector<uint8_t> bytes;
  REQUIRE(link.poll(0, &bytes) == DeviceLink::Event::kConnected);
  CHECK(link.poll(400'000, &bytes) == DeviceLink::Event::kNone);
  CHECK(link.poll(600'000, &bytes) == DeviceLink::Event::kDisconnected);
  CHECK(link.lastError().find("no data") == 0);
}

TEST_CASE("an absent device is retried and is not fatal") {
  SerialLinkOptions options;
  options.device = "/nonexistent/ttyUSB9";
  DeviceLink link(options);
  std::vector<uint8_t> bytes;
  CHECK(link.poll(0, &bytes) == DeviceLink::Event::kNone);
  CHECK(link.lastError().find("No such file") != std::string::npos);
  CHECK_FALSE(link.connected());
}

}  // namespace cairn::drivers
