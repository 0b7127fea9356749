#include "cosim/bridge/serial_tcp_server.h"

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <algorithm>
#include <array>
#include <boost/asio.hpp>
#include <chrono>
#include <stdexcept>

#include "cosim/bridge/listen.h"

extern "C" {
#include <simavr/avr_uart.h>
}

namespace cosim::bridge {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

// Fixed-capacity byte queue that drops its oldest byte when full; no
// allocation after construction (it is filled from a simavr hook).
class ByteRing {
 public:
  explicit ByteRing(std::size_t capacity) : bytes_(std::max<std::size_t>(capacity, 1)) {}
  // Returns true when a byte had to be dropped to make room.
  bool Push(std::uint8_t b) noexcept {
    bool dropped = false;
    if (count_ == bytes_.size()) {
      head_ = (head_ + 1) % bytes_.size();
      --count_;
      dropped = true;
    }
    bytes_[(head_ + count_) % bytes_.size()] = b;
    ++count_;
    return dropped;
  }
  bool empty() const noexcept { return count_ == 0; }
  // Moves up to out.size() bytes from the front into out; returns how many.
  std::size_t PopInto(std::vector<std::uint8_t>& out, std::size_t max) noexcept {
    const std::size_t n = std::min(max, count_);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = bytes_[(head_ + i) % bytes_.size()];
    head_ = (head_ + n) % bytes_.size();
    count_ -= n;
    return n;
  }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

constexpr std::size_t kWriteChunk = 4096;
constexpr std::size_t kReadChunk = 512;
constexpr std::chrono::microseconds kAcceptInterval{50};

}  // namespace

struct SerialTcpServer::Impl {
  struct Client {
    Client(int id_, tcp::socket s, std::size_t queue) : id(id_), socket(std::move(s)), out(queue) {
      in_buffer.fill(0);
      write_buffer.reserve(kWriteChunk);
    }
    int id;
    tcp::socket socket;
    ByteRing out;
    std::vector<std::uint8_t> write_buffer;  // bytes of the write in flight
    std::array<std::uint8_t, kReadChunk> in_buffer;
    bool open = true;
    bool reading = false;
    bool writing = false;
  };
  using ClientPtr = std::shared_ptr<Client>;

  Impl(const Avr& avr_, const SerialTcpOptions& options_)
      : avr(avr_.raw()), options(options_), acceptor(io), feeder(avr_, options_.uart, options_.input_queue_bytes) {
    const std::string name = "--serial-tcp " + options.endpoint.ToString();
    bound_port = bridge::Listen(acceptor, options.endpoint, name);

    output_irq = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(options.uart), UART_IRQ_OUTPUT);
    if (output_irq == nullptr) throw std::runtime_error(name + ": MCU has no UART" + options.uart);
    avr_irq_register_notify(output_irq, &Impl::OnFirmwareByte, this);
  }

  ~Impl() {
    avr_irq_unregister_notify(output_irq, &Impl::OnFirmwareByte, this);
    Shutdown();
  }

  static void OnFirmwareByte(avr_irq_t*, std::uint32_t value, void* param) noexcept {
    auto& self = *static_cast<Impl*>(param);
    // A client whose connect() has completed is connected: it must see this
    // byte even if no Poll() has run since (the kernel finished the
    // handshake, only the accept was outstanding). Without this, whatever
    // the firmware sent between a connect and the next poll was lost, e.g.
    // the first bytes of a banner printed right after reset.
    // One accept() per byte made a UART-heavy run with no client 5x slower,
    // so it is tried at most every kAcceptInterval of wall time: a client
    // cannot tell a connection accepted that much later from one it made
    // later, and whatever it sends is read (after an accept) at a poll.
    const auto now = std::chrono::steady_clock::now();
    if (now - self.last_accept_attempt >= kAcceptInterval) {
      try {
        self.AcceptPending();
      } catch (...) {
        // Out of memory for a new client: it is accepted at the next poll.
      }
    }
    ++self.stats.bytes_from_firmware;
    for (const ClientPtr& c : self.clients) {
      if (c->open && c->out.Push(static_cast<std::uint8_t>(value))) {
        ++self.stats.bytes_dropped;
        ++self.dropped_by_client[static_cast<std::size_t>(c->id)];
      }
    }
  }

  // Takes every connection the kernel has completed, without blocking (one
  // system call when there is none).
  void AcceptPending() {
    last_accept_attempt = std::chrono::steady_clock::now();
    ++stats.accept_attempts;
    while (!closed) {
      boost::system::error_code ec;
      tcp::socket socket(io);
      acceptor.accept(socket, ec);
      if (ec) return;  // would_block, or a transient error retried at the next call
      boost::system::error_code ignored;
      if (clients.size() >= options.max_clients) {
        ++stats.clients_refused;
        socket.close(ignored);
        continue;
      }
      socket.set_option(tcp::no_delay(true), ignored);
      socket.non_blocking(true, ignored);
      if (options.socket_send_buffer_bytes > 0) {
        socket.set_option(asio::socket_base::send_buffer_size(options.socket_send_buffer_bytes), ignored);
      }
      const int id = static_cast<int>(dropped_by_client.size());
      dropped_by_client.push_back(0);
      auto client = std::make_shared<Client>(id, std::move(socket), options.client_queue_bytes);
      clients.push_back(client);
      ++stats.clients_accepted;
      StartRead(client);
    }
  }

  void StartRead(const ClientPtr& c) {
    if (!c->open || c->reading || closed) return;
    const std::size_t room = std::min(feeder.room(), c->in_buffer.size());
    if (room == 0) return;  // paused until the UART has taken some bytes
    c->reading = true;
    c->socket.async_read_some(asio::buffer(c->in_buffer.data(), room),
                              [this, c](const boost::system::error_code& ec, std::size_t n) {
                                c->reading = false;
                                if (ec) {
                                  Drop(c);
                                  return;
                                }
                                // Arrival time: the simulated cycle of this poll.
                                for (std::size_t i = 0; i < n; ++i) feeder.Push(c->in_buffer[i], c->id);
                                stats.bytes_from_clients += n;
                                StartRead(c);
                              });
  }

  void StartWrite(const ClientPtr& c) {
    if (!c->open || c->writing || c->out.empty()) return;
    c->out.PopInto(c->write_buffer, kWriteChunk);
    c->writing = true;
    asio::async_write(c->socket, asio::buffer(c->write_buffer),
                      [this, c](const boost::system::error_code& ec, std::size_t n) {
                        c->writing = false;
                        if (ec) {
                          Drop(c);
                          return;
                        }
                        stats.bytes_to_clients += n;
                        StartWrite(c);
                      });
  }

  void Drop(const ClientPtr& c) {
    if (!c->open) return;
    c->open = false;
    boost::system::error_code ignored;
    c->socket.shutdown(tcp::socket::shutdown_both, ignored);
    c->socket.close(ignored);
    clients.erase(std::remove(clients.begin(), clients.end(), c), clients.end());
  }

  void PollNow() {
    if (closed) return;
    last_poll_cycle = avr->cycle;
    AcceptPending();
    for (const ClientPtr& c : std::vector<ClientPtr>(clients)) {
      StartWrite(c);
      StartRead(c);  // resumes a read paused by a full feeder
    }
    if (io.stopped()) io.restart();
    io.poll();
  }

  void Close(int flush_timeout_ms) {
    if (closed) return;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(flush_timeout_ms);
    while (std::chrono::steady_clock::now() < deadline) {
      bool pending = false;
      for (const ClientPtr& c : std::vector<ClientPtr>(clients)) {
        StartWrite(c);
        pending = pending || c->writing || !c->out.empty();
      }
      if (!pending) break;
      if (io.stopped()) io.restart();
      io.run_for(std::chrono::milliseconds(5));
    }
    Shutdown();
  }

  void Shutdown() {
    if (closed) return;
    closed = true;
    boost::system::error_code ignored;
    acceptor.close(ignored);
    for (const ClientPtr& c : std::vector<ClientPtr>(clients)) Drop(c);
    // Let the aborted handlers run now, while everything they touch exists.
    io.restart();
    io.poll();
  }

  avr_t* avr;
  SerialTcpOptions options;
  asio::io_context io;
  tcp::acceptor acceptor;
  UartFeeder feeder;
  avr_irq_t* output_irq = nullptr;
  std::vector<ClientPtr> clients;
  std::vector<std::uint64_t> dropped_by_client;
  SerialTcpStats stats;
  std::uint16_t bound_port = 0;
  std::uint64_t last_poll_cycle = 0;
  std::chrono::steady_clock::time_point last_accept_attempt{};  // the epoch: the first byte tries at once
  bool closed = false;
};

SerialTcpServer::SerialTcpServer(const Avr& avr, const SerialTcpOptions& options)
    : impl_(std::make_unique<Impl>(avr, options)) {}

SerialTcpServer::~SerialTcpServer() = default;

void SerialTcpServer::Poll() {
  if (impl_->avr->cycle - impl_->last_poll_cycle < impl_->options.poll_interval_cycles) return;
  impl_->PollNow();
}

void SerialTcpServer::PollNow() { impl_->PollNow(); }

void SerialTcpServer::Close(int flush_timeout_ms) { impl_->Close(flush_timeout_ms); }

std::uint16_t SerialTcpServer::port() const noexcept { return impl_->bound_port; }

SerialTcpStats SerialTcpServer::stats() const noexcept {
  SerialTcpStats s = impl_->stats;
  s.clients_connected = impl_->clients.size();
  return s;
}

std::vector<std::uint64_t> SerialTcpServer::dropped_per_client() const { return impl_->dropped_by_client; }

const std::vector<SerialInputRecord>& SerialTcpServer::input_log() const noexcept { return impl_->feeder.log(); }

}  // namespace cosim::bridge
