#pragma once
// --serial-tcp: a TCP server carrying one UART of the MCU. Every byte the
// firmware transmits goes to every connected client; bytes clients send
// enter the UART receiver at its byte rate from the simulated time Poll()
// sees them (see UartFeeder). Nothing here blocks and no thread runs: the
// engine calls Poll() between runs of the CPU.
//
// A client is connected 50 us of wall time after its connect() returns:
// pending connections are accepted at every poll and, at most every 50 us
// of wall time, before a byte the firmware sends, so a client sees every
// byte sent from then on, however far apart the polls are.
//
// Robustness: clients come and go at any time; each has a bounded output
// queue that drops its oldest bytes (counted) rather than stall the
// simulation when the client does not read; input is bounded by pausing
// reads (TCP flow control pushes back on the sender) while the feeder's
// queue is full; connections beyond max_clients are refused.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/bridge/endpoint.h"
#include "cosim/bridge/uart_feeder.h"

namespace cosim::bridge {

struct SerialTcpOptions {
  Endpoint endpoint;  // default 127.0.0.1, port 0 = any free port
  char uart = '0';
  std::size_t client_queue_bytes = 64 * 1024;  // per client, firmware -> client
  std::size_t input_queue_bytes = 4096;        // clients -> UART, all clients together
  std::size_t max_clients = 8;
  // Kernel send buffer per client socket (SO_SNDBUF); 0 keeps the system's.
  // What the kernel holds is outside the bounded queue, so a small value
  // makes "oldest dropped" apply sooner to a client that does not read.
  int socket_send_buffer_bytes = 0;
  // Poll() does real work at most this often in simulated time: a system
  // call per 10 us quantum would cost more than the firmware. 1600 cycles
  // = 100 us, far below what a person or a terminal can notice.
  std::uint64_t poll_interval_cycles = 1600;
};

struct SerialTcpStats {
  std::uint64_t clients_accepted = 0;
  std::uint64_t clients_refused = 0;  // beyond max_clients
  std::size_t clients_connected = 0;
  std::uint64_t bytes_from_firmware = 0;
  std::uint64_t bytes_to_clients = 0;    // written to sockets, summed over clients
  std::uint64_t bytes_dropped = 0;       // oldest bytes dropped from full client queues
  std::uint64_t bytes_from_clients = 0;  // queued for the UART
  std::uint64_t accept_attempts = 0;     // accept() rounds: polls, and at most one per 50 us of wall time per byte
};

class SerialTcpServer {
 public:
  // Binds and listens at once. Throws std::runtime_error with a one-line
  // message naming the endpoint (e.g. "--serial-tcp 127.0.0.1:5000: address
  // already in use") when it cannot.
  SerialTcpServer(const Avr& avr, const SerialTcpOptions& options);
  ~SerialTcpServer();
  SerialTcpServer(const SerialTcpServer&) = delete;
  SerialTcpServer& operator=(const SerialTcpServer&) = delete;

  // Accepts, reads and writes whatever is ready; never blocks.
  void Poll();
  // The same, regardless of poll_interval_cycles (e.g. while the CPU is
  // halted in GDB or at the end of a run).
  void PollNow();
  // Flushes what the clients can take within `flush_timeout_ms` of wall
  // time, then closes every connection and the listening socket.
  void Close(int flush_timeout_ms = 200);

  std::uint16_t port() const noexcept;  // the bound port (useful with port 0)
  SerialTcpStats stats() const noexcept;
  // Per-client drop counts, in connection order (closed clients included).
  std::vector<std::uint64_t> dropped_per_client() const;
  // Every byte fed to the UART, with its cycles: replaying these arrival
  // cycles reproduces the run exactly.
  const std::vector<SerialInputRecord>& input_log() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim::bridge
