#include "dashboard_access.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "dashboard_options.h"

namespace cairn::dashboard {

bool isLoopback(const std::string& address) {
  return address == "127.0.0.1" || address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

std::string randomToken() {
  std::random_device device;
  char hex[33];
  for (int i = 0; i < 32; i += 8) std::snprintf(hex + i, 9, "%08x", device());
  return std::string(hex, 32);
}

void writeTokenFile(const std::string& path, const std::string& token) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  const std::string line = token + "\n";
  const bool written = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  ::close(fd);
  if (!written || std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
}

Access resolveAccess(const DashboardOptions& options, const std::string& token_env) {
  Access access;
  if (!options.token.empty()) {
    access.token = options.token;
    access.token_source = "config";
  } else if (!token_env.empty()) {
    access.token = token_env;
    access.token_source = "environment";
  } else {
    access.token = randomToken();
    access.token_source = options.token_file;
  }
  web::WebServerOptions& web = access.web;
  web.bind_address = options.bind_address;
  web.port = options.port;
  web.static_dir = options.static_dir;
  web.max_queued_frames = static_cast<size_t>(options.max_queued_frames);
  web.max_message_bytes = static_cast<size_t>(options.max_message_bytes);
  web.token = access.token;
  web.allowed_origins = options.allowed_origins;
  web.idle_timeout_s = options.idle_timeout_s;
  web.max_clients = static_cast<size_t>(options.max_clients);
  const bool loopback = isLoopback(options.bind_address);
  web.stream_needs_token = !loopback;
  // On loopback only the machine's own names, plus any configured; beyond it, the
  // configured names (none: any, since the token gates everything there).
  web.allowed_hosts = options.allowed_hosts;
  if (loopback) {
    for (const char* name : {"127.0.0.1", "localhost", "[::1]"}) web.allowed_hosts.emplace_back(name);
    if (options.bind_address != "127.0.0.1" && options.bind_address != "localhost") web.allowed_hosts.push_back(options.bind_address);
  }
  return access;
}

}  // namespace cairn::dashboard
