#include "control/lcm_url.h"

#include "testing/catch.h"

namespace cairn::procman {

TEST_CASE("udpm URLs get a receive buffer unless they name one") {
  CHECK(withReceiveBuffer("udpm://239.255.76.67:7667?ttl=0", 8388608) ==
        "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608");
  CHECK(withReceiveBuffer("udpm://239.255.76.67:7667", 1024) == "udpm://239.255.76.67:7667?recv_buf_size=1024");
  CHECK(withReceiveBuffer("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536", 8388608) ==
        "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536");
  CHECK(withReceiveBuffer("memq://", 1024) == "memq://");
}

TEST_CASE("a command's LCM URL comes from its env, else the deputy's, else LCM's default") {
  CHECK(commandLcmUrl({"A=1", "LCM_DEFAULT_URL=udpm://239.255.76.67:9000?ttl=0"}, "udpm://x") ==
        "udpm://239.255.76.67:9000?ttl=0");
  CHECK(commandLcmUrl({}, "udpm://239.255.76.67:7000?ttl=0") == "udpm://239.255.76.67:7000?ttl=0");
  CHECK(commandLcmUrl({}, nullptr) == "udpm://239.255.76.67:7667?ttl=0");
}

}  // namespace cairn::procman
