#pragma once

// HTTP and WebSocket on one port (Boost.Beast), on its own I/O thread. Static files
// are served from a folder; /ws upgrades to a WebSocket over which the server
// broadcasts binary frames and receives the browsers' text messages. A client that
// cannot keep up loses its oldest queued frames (counted), never the server's time.

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace cairn::web {

struct WebServerOptions {
  std::string bind_address = "127.0.0.1";
  int port = 8080;  // 0: any free port
  std::string static_dir;
  // URL paths served from other files, e.g. "/vendor/msgpack.min.js" -> a node_modules path.
  std::map<std::string, std::string> aliases;
  size_t max_queued_frames = 64;  // per client
  size_t max_message_bytes = 64 * 1024;  // a larger browser message closes that client
};

struct WebServerStats {
  int clients = 0;
  long http_requests = 0;
  long http_errors = 0;  // bad requests and missing files
  long frames_sent = 0;
  long frames_dropped = 0;
  long messages_received = 0;
  long clients_dropped_on_error = 0;
};

class WebServer {
 public:
  explicit WebServer(WebServerOptions options);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // Binds and starts the I/O thread; throws std::runtime_error (e.g. port in use).
  void start();
  void stop();
  int port() const { return port_; }

  // Thread-safe. A frame for every client; a sticky frame (by key) is also kept and
  // sent to every client that connects later (the latest map, the latest scan ...).
  void broadcast(const std::string& frame);
  void setSticky(const std::string& key, const std::string& frame);
  // Thread-safe: the messages browsers sent since the last call.
  std::vector<std::string> takeIncoming();
  WebServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace cairn::web
