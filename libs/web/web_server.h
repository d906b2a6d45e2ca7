#pragma once

// HTTP and WebSocket on one port (Boost.Beast), on its own I/O thread. Static files
// are served from a folder; /ws upgrades to a WebSocket over which the server
// broadcasts binary frames and receives the browsers' text messages. A client that
// cannot keep up loses its oldest queued frames (counted), never the server's time.
//
// Who may do what:
// - Host: every request must name an allowed host (DNS rebinding: a page of another
//   site that resolves its own name to 127.0.0.1 still sends its own name).
// - Origin: a browser's WebSocket upgrade must come from the page's own origin (or a
//   configured one), so another site open in the operator's browser cannot connect.
// - Token: a session is authorised when its upgrade (/ws?token=...) carries the token
//   (compared in constant time); with stream_needs_token an upgrade without it is refused.
// Accept errors (EMFILE ...) pause accepting briefly, never for good; silent WebSocket
// peers are dropped after idle_timeout_s (pings keep live browsers connected).
//
// Rooms: every session is in one room ("" until moved). A broadcast or sticky frame goes
// to one room, so several views (the live bus, a log played back for one browser) share
// one server; a session moved to another room gets that room's sticky frames first.

#include <atomic>
#include <cstdint>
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
  std::vector<std::string> allowed_hosts;    // Host header names (without port); empty: any
  std::vector<std::string> allowed_origins;  // beyond the page's own origin, e.g. "http://laptop:8080"
  std::string token;                         // authorises sessions; "" authorises none
  bool stream_needs_token = false;           // refuse upgrades without the token
  double idle_timeout_s = 30.0;
  size_t max_clients = 32;
};

// A browser message, its session and whether that session carried the token.
struct Incoming {
  std::string text;
  bool authorized = false;
  uint64_t session = 0;
};

// A session that connected (opened) or went away.
struct SessionEvent {
  uint64_t session = 0;
  bool opened = false;
  bool authorized = false;
};

// Equal strings in time that does not depend on where they differ.
bool constantTimeEquals(const std::string& a, const std::string& b);

struct WebServerStats {
  int clients = 0;
  long http_requests = 0;
  long http_errors = 0;  // bad requests and missing files
  long frames_sent = 0;
  long frames_dropped = 0;
  long messages_received = 0;
  long clients_dropped_on_error = 0;
  long rejected_host = 0;     // requests naming a host that is not allowed
  long rejected_origin = 0;   // upgrades from another site's page
  long rejected_token = 0;    // upgrades without the token where the stream needs it, or over max_clients
  long accept_errors = 0;     // accept() failures (EMFILE ...), each followed by a retry
  long idle_timeouts = 0;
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

  // Thread-safe. A frame for every client of a room; a sticky frame (by key) is also kept
  // and sent to every client that joins the room later (the latest map, scan ...).
  void broadcast(const std::string& frame, const std::string& room = "");
  void setSticky(const std::string& key, const std::string& frame, const std::string& room = "");
  // Thread-safe. A frame for one session (dropped when it has gone).
  void sendTo(uint64_t session, const std::string& frame);
  // Thread-safe. Moves a session to a room; it gets the room's sticky frames, in order
  // after anything sent to it before.
  void joinRoom(uint64_t session, const std::string& room);
  // Thread-safe. Forgets a room's sticky frames.
  void clearRoom(const std::string& room);
  // Thread-safe: the messages browsers sent since the last call.
  std::vector<Incoming> takeIncoming();
  // Thread-safe: sessions opened and closed since the last call, in order.
  std::vector<SessionEvent> takeSessionEvents();
  WebServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace cairn::web
