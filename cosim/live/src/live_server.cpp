#include "cosim/live/live_server.h"

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <stdexcept>

#include "cosim/bridge/listen.h"
#include "cosim/report_text.h"

namespace cosim::live {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

std::string JsonString(std::string_view s) { return JsonQuoted(s, HighBytes::kAsCodePoints); }

namespace {

constexpr std::size_t kMaxPendingHttp = 16;  // connections still sending their request
constexpr std::size_t kMaxEventBytes = 64 * 1024;

}  // namespace

struct LiveServer::Impl {
  // One WebSocket client.
  struct Session {
    explicit Session(beast::tcp_stream&& stream) : ws(std::move(stream)) {}
    websocket::stream<beast::tcp_stream> ws;
    beast::flat_buffer read_buffer;
    std::string write_buffer;  // the message in flight
    std::deque<std::string> events;
    std::size_t event_bytes = 0;
    std::string console;  // not yet sent
    std::string frame;    // the newest frame not yet sent
    Clock::time_point last_frame{};
    Clock::time_point last_console{};
    bool open = false;  // handshake done
    bool writing = false;
    bool closed = false;
  };
  using SessionPtr = std::shared_ptr<Session>;

  // A connection still sending its HTTP request.
  struct Request {
    explicit Request(tcp::socket socket) : stream(std::move(socket)) {}
    beast::tcp_stream stream;
    beast::flat_buffer buffer;
    http::request<http::string_body> request;
    http::response<http::string_body> response;
    bool done = false;
  };
  using RequestPtr = std::shared_ptr<Request>;

  Impl(const LiveServerOptions& options_, std::string page_) : options(options_), page(std::move(page_)), acceptor(io) {
    const std::string name = options.option_name + " " + options.endpoint.ToString();
    bound_port = bridge::Listen(acceptor, options.endpoint, name);
  }

  ~Impl() { Shutdown(); }

  void AcceptPending() {
    while (!closed) {
      boost::system::error_code ec;
      tcp::socket socket(io);
      acceptor.accept(socket, ec);
      if (ec) return;
      boost::system::error_code ignored;
      if (requests.size() >= kMaxPendingHttp) {
        ++stats.clients_refused;
        socket.close(ignored);
        continue;
      }
      socket.set_option(tcp::no_delay(true), ignored);
      if (options.socket_send_buffer_bytes > 0) {
        socket.set_option(asio::socket_base::send_buffer_size(options.socket_send_buffer_bytes), ignored);
      }
      auto request = std::make_shared<Request>(std::move(socket));
      requests.push_back(request);
      request->stream.expires_after(options.request_timeout);
      http::async_read(request->stream, request->buffer, request->request,
                       [this, request](const boost::system::error_code& e, std::size_t) { OnRequest(request, e); });
    }
  }

  void Forget(const RequestPtr& r) {
    r->done = true;
    requests.erase(std::remove(requests.begin(), requests.end(), r), requests.end());
  }

  void OnRequest(const RequestPtr& r, const boost::system::error_code& ec) {
    if (ec || closed) {
      boost::system::error_code ignored;
      r->stream.socket().close(ignored);
      Forget(r);
      return;
    }
    ++stats.http_requests;
    const std::string target(r->request.target());
    if (websocket::is_upgrade(r->request)) {
      Forget(r);
      if (sessions.size() >= options.max_clients) {
        ++stats.clients_refused;
        Respond(r, http::status::service_unavailable, "text/plain", "too many live views\n");
        return;
      }
      // The request's deadline must not outlive it: the WebSocket has its own.
      r->stream.expires_never();
      auto session = std::make_shared<Session>(std::move(r->stream));
      sessions.push_back(session);
      ++stats.clients_accepted;
      session->ws.set_option(
          websocket::stream_base::timeout{std::chrono::seconds(30), websocket::stream_base::none(), false});
      session->ws.read_message_max(options.max_message_bytes);
      session->ws.async_accept(r->request, [this, session](const boost::system::error_code& e) {
        if (e) {
          Drop(session);
          return;
        }
        session->open = true;
        // The greeting is not dropped for room, whatever its size.
        for (const std::string& m : greeting) {
          session->events.push_back(m);
          session->event_bytes += m.size();
        }
        StartRead(session);
        StartWrite(session);
      });
      return;
    }
    if (r->request.method() == http::verb::get && (target == "/" || target == "/index.html")) {
      Forget(r);
      Respond(r, http::status::ok, "text/html; charset=utf-8", page);
    } else {
      Forget(r);
      Respond(r, http::status::not_found, "text/plain", "not found\n");
    }
  }

  void Respond(const RequestPtr& r, http::status status, const char* type, const std::string& body) {
    r->response = http::response<http::string_body>(status, r->request.version());
    r->response.set(http::field::content_type, type);
    r->response.set(http::field::cache_control, "no-store");
    r->response.keep_alive(false);
    r->response.body() = body;
    r->response.prepare_payload();
    r->stream.expires_after(options.request_timeout);
    http::async_write(r->stream, r->response, [r](const boost::system::error_code&, std::size_t) {
      boost::system::error_code ignored;
      r->stream.socket().shutdown(tcp::socket::shutdown_send, ignored);
      r->stream.socket().close(ignored);
    });
  }

  void StartRead(const SessionPtr& s) {
    if (s->closed) return;
    s->ws.async_read(s->read_buffer, [this, s](const boost::system::error_code& ec, std::size_t) {
      if (ec) {
        Drop(s);
        return;
      }
      ++stats.messages_received;
      if (messages.size() < 1024) messages.push_back(beast::buffers_to_string(s->read_buffer.data()));
      s->read_buffer.consume(s->read_buffer.size());
      StartRead(s);
    });
  }

  // Drops the oldest queued events for room: a view that does not read loses them.
  void Queue(Session& s, const std::string& json) {
    while (!s.events.empty() && s.event_bytes + json.size() > kMaxEventBytes) {
      s.event_bytes -= s.events.front().size();
      s.events.pop_front();
    }
    s.events.push_back(json);
    s.event_bytes += json.size();
  }

  void StartWrite(const SessionPtr& s) {
    if (!s->open || s->writing || s->closed) return;
    const auto now = Clock::now();
    if (!s->events.empty()) {
      s->write_buffer = std::move(s->events.front());
      s->event_bytes -= s->write_buffer.size();
      s->events.pop_front();
    } else if (!s->console.empty() && now - s->last_console >= options.console_interval) {
      s->last_console = now;
      s->write_buffer = "{\"type\":\"console\",\"text\":" + JsonString(s->console) + "}";
      s->console.clear();
    } else if (!s->frame.empty() && now - s->last_frame >= options.frame_interval) {
      s->write_buffer = std::move(s->frame);
      s->frame.clear();
      s->last_frame = now;
      ++stats.frames_sent;
    } else {
      return;
    }
    s->writing = true;
    s->ws.text(true);
    s->ws.async_write(asio::buffer(s->write_buffer), [this, s](const boost::system::error_code& ec, std::size_t) {
      s->writing = false;
      if (ec) {
        Drop(s);
        return;
      }
      StartWrite(s);
    });
  }

  void Drop(const SessionPtr& s) {
    if (s->closed) return;
    s->closed = true;
    boost::system::error_code ignored;
    beast::get_lowest_layer(s->ws).socket().close(ignored);
    sessions.erase(std::remove(sessions.begin(), sessions.end(), s), sessions.end());
  }

  void Poll() {
    if (closed) return;
    AcceptPending();
    for (const SessionPtr& s : std::vector<SessionPtr>(sessions)) StartWrite(s);
    if (io.stopped()) io.restart();
    io.poll();
  }

  void RunFor(std::chrono::milliseconds wait) {
    const auto deadline = Clock::now() + wait;
    do {
      Poll();
      if (closed) return;
      // A frame waiting for its interval is due within frame_interval: look
      // again at least that often.
      const auto left = deadline - Clock::now();
      if (left <= Clock::duration::zero()) break;
      io.restart();
      io.run_one_for(std::min<Clock::duration>(left, std::chrono::milliseconds(5)));
    } while (Clock::now() < deadline);
  }

  void Close(std::chrono::milliseconds flush_timeout) {
    if (closed) return;
    const auto deadline = Clock::now() + flush_timeout;
    while (Clock::now() < deadline) {
      bool pending = false;
      for (const SessionPtr& s : std::vector<SessionPtr>(sessions)) {
        s->frame.clear();  // the newest frame went out already or is stale
        s->last_console = {};
        StartWrite(s);
        pending = pending || (s->open && (s->writing || !s->events.empty() || !s->console.empty()));
      }
      if (!pending) break;
      io.restart();
      io.run_for(std::chrono::milliseconds(5));
    }
    Shutdown();
  }

  void Shutdown() {
    if (closed) return;
    closed = true;
    boost::system::error_code ignored;
    acceptor.close(ignored);
    for (const SessionPtr& s : std::vector<SessionPtr>(sessions)) Drop(s);
    for (const RequestPtr& r : std::vector<RequestPtr>(requests)) {
      r->stream.socket().close(ignored);
      Forget(r);
    }
    // Let the aborted handlers run now, while everything they touch exists.
    io.restart();
    io.poll();
  }

  LiveServerOptions options;
  std::string page;
  asio::io_context io;
  tcp::acceptor acceptor;
  std::vector<SessionPtr> sessions;
  std::vector<RequestPtr> requests;
  std::vector<std::string> messages;
  std::vector<std::string> greeting;
  LiveServerStats stats;
  std::uint16_t bound_port = 0;
  bool closed = false;
};

LiveServer::LiveServer(const LiveServerOptions& options, std::string page)
    : impl_(std::make_unique<Impl>(options, std::move(page))) {}

LiveServer::~LiveServer() = default;

void LiveServer::SetGreeting(std::vector<std::string> messages) { impl_->greeting = std::move(messages); }

void LiveServer::PublishFrame(std::string json) {
  for (const auto& s : impl_->sessions) {
    if (!s->open) continue;
    if (!s->frame.empty()) ++impl_->stats.frames_skipped;
    s->frame = json;
  }
}

void LiveServer::PublishConsole(std::string_view bytes) {
  const std::size_t cap = std::max<std::size_t>(impl_->options.console_queue_bytes, 1);
  for (const auto& s : impl_->sessions) {
    if (!s->open) continue;
    s->console.append(bytes);
    if (s->console.size() > cap) {
      impl_->stats.console_bytes_dropped += s->console.size() - cap;
      s->console.erase(0, s->console.size() - cap);
    }
  }
}

void LiveServer::Broadcast(std::string json) {
  for (const auto& s : impl_->sessions) {
    if (s->open) impl_->Queue(*s, json);
  }
}

void LiveServer::Poll() { impl_->Poll(); }

void LiveServer::RunFor(std::chrono::milliseconds wait) { impl_->RunFor(wait); }

std::vector<std::string> LiveServer::TakeMessages() { return std::exchange(impl_->messages, {}); }

void LiveServer::Close(std::chrono::milliseconds flush_timeout) { impl_->Close(flush_timeout); }

std::uint16_t LiveServer::port() const noexcept { return impl_->bound_port; }

LiveServerStats LiveServer::stats() const noexcept {
  LiveServerStats s = impl_->stats;
  s.clients_connected = impl_->sessions.size();
  return s;
}

}  // namespace cosim::live
