#pragma once

// The LCM URL procman hands its commands. A burst (a map, a log replay, a stalled CPU)
// overflows a UDP socket's default 208 KB receive buffer and the kernel drops what does
// not fit, before any process sees it; so every udpm URL a command gets asks for a larger
// buffer unless it names one (the kernel caps it at net.core.rmem_max, which
// scripts/lcm-loopback.sh raises).

#include <string>
#include <vector>

namespace cairn::procman {

constexpr long kDefaultLcmReceiveBufferBytes = 8L << 20;

// `url` with recv_buf_size=bytes added when it is udpm and has none; other URLs unchanged.
std::string withReceiveBuffer(const std::string& url, long bytes);

// The URL a command inherits: LCM_DEFAULT_URL from its env entries, else from `inherited`
// (the deputy's own), else LCM's default with ttl=0.
std::string commandLcmUrl(const std::vector<std::string>& env, const char* inherited);

}  // namespace cairn::procman
