#pragma once
// --live and `cosim view`: an HTTP server that serves one page (live_page.h)
// and carries its WebSocket. Like the serial TCP bridge it runs on an Asio
// loop that the caller polls between runs of the CPU: nothing here blocks
// and no thread runs.
//
// What the page says to the server is one short text line per message
// ("serial TEXT", "push N", "pause", "resume", "speed X"); what the server
// says is JSON (hello, frame, console, event). Each client has bounded
// queues: a frame replaces the one it has not sent yet (a slow browser sees
// fewer frames), console text drops its oldest bytes (counted), and a client
// whose socket stays full simply gets nothing more; the simulation never
// waits for one. Connections beyond max_clients are refused, an HTTP request
// that does not arrive whole within request_timeout is dropped.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/bridge/endpoint.h"

namespace cosim::live {

struct LiveServerOptions {
  bridge::Endpoint endpoint;           // default 127.0.0.1, port 0 = any free port
  std::string option_name = "--live";  // names the server in errors
  std::size_t max_clients = 16;
  std::chrono::milliseconds frame_interval{1000 / 60};  // at most 60 frames a second per client
  std::chrono::milliseconds console_interval{50};       // console text batched: at most 20 messages a second
  std::size_t console_queue_bytes = 64 * 1024;          // per client, firmware -> page
  std::size_t max_message_bytes = 4096;                 // a page's message (typed line)
  std::chrono::milliseconds request_timeout{5000};
  int socket_send_buffer_bytes = 0;  // SO_SNDBUF per client; 0 keeps the system's
};

struct LiveServerStats {
  std::uint64_t http_requests = 0;
  std::uint64_t clients_accepted = 0;  // WebSocket sessions
  std::uint64_t clients_refused = 0;   // beyond max_clients
  std::size_t clients_connected = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_skipped = 0;  // replaced before a slow client could take them
  std::uint64_t console_bytes_dropped = 0;
  std::uint64_t messages_received = 0;
};

class LiveServer {
 public:
  // Binds and listens at once; throws std::runtime_error "--live HOST:PORT:
  // why" when it cannot. `page` is the HTML served at "/".
  LiveServer(const LiveServerOptions& options, std::string page);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  // Sent to every client when it connects, in order (kept for later ones).
  void SetGreeting(std::vector<std::string> messages);
  // The newest state (a JSON object); each client gets it at most once per
  // frame_interval of wall time, the newest one when it is ready.
  void PublishFrame(std::string json);
  // Firmware output, appended to every client's console queue.
  void PublishConsole(std::string_view bytes);
  // A JSON message every client gets (queued, in order; bounded like console text).
  void Broadcast(std::string json);

  // Does whatever the sockets allow now; never blocks.
  void Poll();
  // Serves for up to `wait` of wall time (while paused or pacing).
  void RunFor(std::chrono::milliseconds wait);
  // What the pages said since the last call, in arrival order.
  std::vector<std::string> TakeMessages();
  // Sends what the clients take within `flush_timeout`, then closes everything.
  void Close(std::chrono::milliseconds flush_timeout = std::chrono::milliseconds(200));

  std::uint16_t port() const noexcept;
  LiveServerStats stats() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `s` as a JSON string literal (quotes included); bytes >= 0x80 are taken as
// Latin-1 (a UART byte is not UTF-8 text).
std::string JsonString(std::string_view s);

}  // namespace cosim::live
