#include "control/lcm_url.h"

namespace cairn::procman {

std::string withReceiveBuffer(const std::string& url, long bytes) {
  if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size=") != std::string::npos) return url;
  return url + (url.find('?') == std::string::npos ? "?" : "&") + "recv_buf_size=" + std::to_string(bytes);
}

std::string commandLcmUrl(const std::vector<std::string>& env, const char* inherited) {
  const std::string key = "LCM_DEFAULT_URL=";
  for (const std::string& entry : env) {
    if (entry.rfind(key, 0) == 0) return entry.substr(key.size());
  }
  return inherited && *inherited ? inherited : "udpm://239.255.76.67:7667?ttl=0";
}

}  // namespace cairn::procman
