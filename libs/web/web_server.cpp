#include "web/web_server.h"

#include <deque>
#include <fstream>
#include <set>
#include <sstream>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace cairn::web {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

namespace {

std::string mimeType(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

// The host name of a Host header value: "localhost:8080" -> "localhost", "[::1]:80" -> "[::1]".
std::string hostName(const std::string& host) {
  if (!host.empty() && host[0] == '[') return host.substr(0, host.find(']') + 1);
  return host.substr(0, host.find(':'));
}

// The value of `key` in the query of a target ("/ws?token=abc&x=1").
std::string queryValue(const std::string& target, const std::string& key) {
  const auto q = target.find('?');
  if (q == std::string::npos) return "";
  size_t at = q + 1;
  while (at < target.size()) {
    const size_t end = std::min(target.find('&', at), target.size());
    const std::string pair = target.substr(at, end - at);
    if (pair.compare(0, key.size() + 1, key + "=") == 0) return pair.substr(key.size() + 1);
    at = end + 1;
  }
  return "";
}

bool readFile(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream buffer;
  buffer << in.rdbuf();
  *out = buffer.str();
  return true;
}

}  // namespace

bool constantTimeEquals(const std::string& a, const std::string& b) {
  // Every byte of the longer string is looked at, whatever matches.
  const size_t n = std::max(a.size(), b.size());
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  return diff == 0;
}

struct WebServer::Impl {
  class WsSession;
  class HttpSession;

  WebServerOptions options;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  net::steady_timer accept_retry{ioc};
  std::thread thread;
  std::set<std::shared_ptr<WsSession>> sessions;  // I/O thread only
  // Per room, the sticky frames by key; I/O thread only.
  std::map<std::string, std::map<std::string, std::shared_ptr<const std::string>>> sticky;
  uint64_t next_session = 1;  // I/O thread only
  mutable std::mutex mutex;  // guards incoming, events and stats
  std::vector<Incoming> incoming;
  std::vector<SessionEvent> events;
  WebServerStats stats;

  explicit Impl(WebServerOptions o) : options(std::move(o)) {}

  void count(long WebServerStats::*field, long n = 1) {
    std::lock_guard<std::mutex> lock(mutex);
    stats.*field += n;
  }

  void updateClients() {
    std::lock_guard<std::mutex> lock(mutex);
    stats.clients = static_cast<int>(sessions.size());
  }

  // Sessions come and go at most max_clients at a time, so their events need no cap.
  void sessionEvent(uint64_t session, bool opened, bool authorized) {
    std::lock_guard<std::mutex> lock(mutex);
    events.push_back({session, opened, authorized});
  }

  std::shared_ptr<WsSession> find(uint64_t id) const;

  void accept();
  http::response<http::string_body> respond(const http::request<http::string_body>& request);
  // Why a request may not be served, or "" when it may.
  std::string hostProblem(const http::request<http::string_body>& request) const;
  std::string upgradeProblem(const http::request<http::string_body>& request, bool authorized) const;
  bool authorized(const http::request<http::string_body>& request) const {
    return !options.token.empty() && constantTimeEquals(queryValue(std::string(request.target()), "token"), options.token);
  }
};

std::string WebServer::Impl::hostProblem(const http::request<http::string_body>& request) const {
  if (options.allowed_hosts.empty()) return "";
  const std::string host = hostName(std::string(request[http::field::host]));
  for (const std::string& allowed : options.allowed_hosts) {
    if (host == allowed) return "";
  }
  return "host '" + host + "' is not allowed";
}

std::string WebServer::Impl::upgradeProblem(const http::request<http::string_body>& request, bool authorized) const {
  const auto origin = request.find(http::field::origin);
  if (origin != request.end()) {
    const std::string value(origin->value());
    bool allowed = value == "http://" + std::string(request[http::field::host]);
    for (const std::string& o : options.allowed_origins) allowed = allowed || value == o;
    if (!allowed) return "origin";
  }
  if (options.stream_needs_token && !authorized) return "token";
  if (sessions.size() >= options.max_clients) return "clients";
  return "";
}

class WebServer::Impl::WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(Impl& server, tcp::socket socket, bool authorized)
      : server_(server), ws_(std::move(socket)), authorized_(authorized), id_(server.next_session++) {}

  uint64_t id() const { return id_; }
  const std::string& room() const { return room_; }
  void join(const std::string& room) {
    room_ = room;
    const auto frames = server_.sticky.find(room);
    if (frames == server_.sticky.end()) return;
    for (const auto& [key, frame] : frames->second) send(frame);
  }

  void start(http::request<http::string_body> request) {
    ws_.binary(true);
    ws_.read_message_max(server_.options.max_message_bytes);
    websocket::stream_base::timeout timeout = websocket::stream_base::timeout::suggested(beast::role_type::server);
    timeout.handshake_timeout = std::chrono::seconds(10);
    timeout.idle_timeout = std::chrono::milliseconds(static_cast<long>(server_.options.idle_timeout_s * 1000));
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->server_.sessions.insert(self);
      self->server_.updateClients();
      self->server_.sessionEvent(self->id_, true, self->authorized_);
      self->join("");
      self->read();
    });
  }

  void send(std::shared_ptr<const std::string> frame) {
    if (queue_.size() >= server_.options.max_queued_frames) {
      // Drop the oldest frame that is not being written right now.
      queue_.erase(queue_.begin() + (writing_ ? 1 : 0));
      server_.count(&WebServerStats::frames_dropped);
    }
    queue_.push_back(std::move(frame));
    if (!writing_) write();
  }

  void close() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

 private:
  void write() {
    writing_ = true;
    ws_.async_write(net::buffer(*queue_.front()), [self = shared_from_this()](beast::error_code ec, size_t) {
      self->queue_.pop_front();
      self->writing_ = false;
      if (ec) return self->drop();
      self->server_.count(&WebServerStats::frames_sent);
      if (!self->queue_.empty()) self->write();
    });
  }

  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) {
        // Oversized or malformed frames (or a reset) end this client only. Beast may report
        // the reset that follows its close of a bad frame rather than the bad frame.
        if (ec == beast::error::timeout) {
          self->server_.count(&WebServerStats::idle_timeouts);
        } else if (ec != websocket::error::closed && ec != net::error::eof && ec != net::error::operation_aborted) {
          self->server_.count(&WebServerStats::clients_dropped_on_error);
        }
        self->close();
        return self->drop();
      }
      {
        std::lock_guard<std::mutex> lock(self->server_.mutex);
        if (self->server_.incoming.size() < 1000) {
          self->server_.incoming.push_back({beast::buffers_to_string(self->buffer_.data()), self->authorized_, self->id_});
        }
        ++self->server_.stats.messages_received;
      }
      self->buffer_.consume(self->buffer_.size());
      self->read();
    });
  }

  void drop() {
    if (server_.sessions.erase(shared_from_this()) == 0) return;  // a write and a read may both fail
    server_.updateClients();
    server_.sessionEvent(id_, false, authorized_);
  }

  Impl& server_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> queue_;
  bool writing_ = false;
  bool authorized_;
  uint64_t id_;
  std::string room_;
};

std::shared_ptr<WebServer::Impl::WsSession> WebServer::Impl::find(uint64_t id) const {
  for (const auto& session : sessions) {
    if (session->id() == id) return session;
  }
  return nullptr;
}

class WebServer::Impl::HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Impl& server, tcp::socket socket) : server_(server), stream_(std::move(socket)) {}

  void read() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) {
        if (ec != http::error::end_of_stream && ec != beast::error::timeout) self->server_.count(&WebServerStats::http_errors);
        return;
      }
      self->server_.count(&WebServerStats::http_requests);
      Impl& server = self->server_;
      http::status refusal = http::status::ok;
      if (!server.hostProblem(self->request_).empty()) {
        server.count(&WebServerStats::rejected_host);
        refusal = http::status::forbidden;
      } else if (websocket::is_upgrade(self->request_) && self->request_.target().substr(0, 3) == "/ws" &&
                 (self->request_.target().size() == 3 || self->request_.target()[3] == '?')) {
        const bool authorized = server.authorized(self->request_);
        const std::string problem = server.upgradeProblem(self->request_, authorized);
        if (problem.empty()) return stream_release(self, authorized);
        server.count(problem == "origin" ? &WebServerStats::rejected_origin : &WebServerStats::rejected_token);
        refusal = problem == "origin"  ? http::status::forbidden
                  : problem == "token" ? http::status::unauthorized
                                       : http::status::service_unavailable;
      }
      auto response = std::make_shared<http::response<http::string_body>>(
          refusal == http::status::ok ? server.respond(self->request_) : refuse(self->request_, refusal));
      http::async_write(self->stream_, *response, [self, response](beast::error_code write_ec, size_t) {
        if (!write_ec && response->keep_alive()) self->read();
      });
    });
  }

 private:
  static void stream_release(const std::shared_ptr<HttpSession>& self, bool authorized) {
    self->stream_.expires_never();
    auto ws = std::make_shared<WsSession>(self->server_, self->stream_.release_socket(), authorized);
    ws->start(std::move(self->request_));
  }

  static http::response<http::string_body> refuse(const http::request<http::string_body>& request, http::status status) {
    http::response<http::string_body> response{status, request.version()};
    response.set(http::field::server, "cairn-dashboard");
    response.set(http::field::content_type, "text/plain");
    response.keep_alive(false);
    response.body() = std::string(http::obsolete_reason(status)) + "\n";
    response.prepare_payload();
    return response;
  }

  Impl& server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

http::response<http::string_body> WebServer::Impl::respond(const http::request<http::string_body>& request) {
  http::response<http::string_body> response;
  response.version(request.version());
  response.keep_alive(request.keep_alive());
  response.set(http::field::server, "cairn-dashboard");
  std::string target(request.target());
  target = target.substr(0, target.find('?'));
  std::string path;
  if (request.method() != http::verb::get && request.method() != http::verb::head) {
    response.result(http::status::method_not_allowed);
  } else if (target.find("..") != std::string::npos || target.empty() || target[0] != '/') {
    response.result(http::status::bad_request);
  } else {
    const auto alias = options.aliases.find(target);
    path = alias != options.aliases.end() ? alias->second
                                          : options.static_dir + (target == "/" ? "/index.html" : target);
    std::string body;
    if (readFile(path, &body)) {
      response.result(http::status::ok);
      response.set(http::field::content_type, mimeType(path));
      response.set(http::field::cache_control, "no-cache");
      response.body() = request.method() == http::verb::head ? "" : std::move(body);
    } else {
      response.result(http::status::not_found);
    }
  }
  if (response.result() != http::status::ok) {
    count(&WebServerStats::http_errors);
    response.set(http::field::content_type, "text/plain");
    response.body() = std::string(http::obsolete_reason(response.result())) + "\n";
  }
  response.prepare_payload();
  return response;
}

void WebServer::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !acceptor.is_open()) return;  // stopped
    if (ec) {
      // Out of descriptors (EMFILE) and the like: try again shortly, when sessions have ended.
      count(&WebServerStats::accept_errors);
      accept_retry.expires_after(std::chrono::milliseconds(100));
      accept_retry.async_wait([this](beast::error_code wait_ec) {
        if (!wait_ec) accept();
      });
      return;
    }
    std::make_shared<HttpSession>(*this, std::move(socket))->read();
    accept();
  });
}

WebServer::WebServer(WebServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

WebServer::~WebServer() { stop(); }

void WebServer::start() {
  beast::error_code ec;
  const auto address = net::ip::make_address(impl_->options.bind_address, ec);
  if (ec) throw std::runtime_error("bad bind address " + impl_->options.bind_address);
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(impl_->options.port));
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen on " + impl_->options.bind_address + ":" +
                             std::to_string(impl_->options.port) + ": " + ec.message());
  }
  port_ = impl_->acceptor.local_endpoint().port();
  impl_->accept();
  impl_->thread = std::thread([this] { impl_->ioc.run(); });
}

void WebServer::stop() {
  if (!impl_->thread.joinable()) return;
  net::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->accept_retry.cancel();
    for (const auto& session : impl_->sessions) session->close();
    impl_->sessions.clear();
    impl_->ioc.stop();
  });
  impl_->thread.join();
}

void WebServer::broadcast(const std::string& frame, const std::string& room) {
  auto shared = std::make_shared<const std::string>(frame);
  net::post(impl_->ioc, [this, shared, room] {
    for (const auto& session : impl_->sessions) {
      if (session->room() == room) session->send(shared);
    }
  });
}

void WebServer::setSticky(const std::string& key, const std::string& frame, const std::string& room) {
  auto shared = std::make_shared<const std::string>(frame);
  net::post(impl_->ioc, [this, key, shared, room] { impl_->sticky[room][key] = shared; });
}

void WebServer::sendTo(uint64_t session, const std::string& frame) {
  auto shared = std::make_shared<const std::string>(frame);
  net::post(impl_->ioc, [this, session, shared] {
    if (auto s = impl_->find(session)) s->send(shared);
  });
}

void WebServer::joinRoom(uint64_t session, const std::string& room) {
  net::post(impl_->ioc, [this, session, room] {
    if (auto s = impl_->find(session)) s->join(room);
  });
}

void WebServer::clearRoom(const std::string& room) {
  net::post(impl_->ioc, [this, room] { impl_->sticky.erase(room); });
}

std::vector<Incoming> WebServer::takeIncoming() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<Incoming> messages;
  messages.swap(impl_->incoming);
  return messages;
}

std::vector<SessionEvent> WebServer::takeSessionEvents() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<SessionEvent> events;
  events.swap(impl_->events);
  return events;
}

WebServerStats WebServer::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

}  // namespace cairn::web
