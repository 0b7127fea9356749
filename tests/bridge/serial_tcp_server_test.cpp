// The TCP serial bridge over loopback, against fixture sketches, with the
// simulation and the test's clients sharing one thread (as in a run).
#include "cosim/bridge/serial_tcp_server.h"

#include <gtest/gtest.h>

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <boost/asio.hpp>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "fixture_path.h"

namespace cosim::bridge {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kStepCycles = 1'600;  // 100 us of simulated time per step

// A test client: blocking connect, then non-blocking reads and writes.
class Client {
 public:
  explicit Client(std::uint16_t port, int receive_buffer_bytes = 0) : socket_(io_) {
    socket_.open(tcp::v4());
    if (receive_buffer_bytes > 0) socket_.set_option(asio::socket_base::receive_buffer_size(receive_buffer_bytes));
    socket_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    socket_.non_blocking(true);
  }
  // Reads whatever has arrived.
  void Drain() {
    std::array<char, 4096> buffer;
    for (;;) {
      boost::system::error_code ec;
      const std::size_t n = socket_.read_some(asio::buffer(buffer), ec);
      if (ec) {
        if (ec != asio::error::would_block) eof_ = true;
        return;
      }
      received_.append(buffer.data(), n);
    }
  }
  // Writes as much as the kernel takes now; returns the count.
  std::size_t Send(const std::string& text) {
    boost::system::error_code ec;
    const std::size_t n = socket_.write_some(asio::buffer(text), ec);
    return ec ? 0 : n;
  }
  void Close() { socket_.close(); }
  const std::string& received() const { return received_; }
  bool eof() const { return eof_; }

 private:
  asio::io_context io_;
  tcp::socket socket_;
  std::string received_;
  bool eof_ = false;
};

struct Rig {
  Rig(const std::string& fixture, SerialTcpOptions options = {})
      : avr(test::FixtureElf(fixture)), server(avr, options) {}
  void Step() {
    avr.RunUntil(avr.cycle() + Cycles{kStepCycles});
    server.Poll();
  }
  // Steps until done() or a bound on simulated and wall time is hit.
  bool StepUntil(const std::function<bool()>& done, double max_simulated_s, double max_wall_s = 10.0) {
    const Cycles end = avr.cycle() + FromSeconds(max_simulated_s, avr.f_cpu_hz());
    const auto wall_end = Clock::now() + std::chrono::duration<double>(max_wall_s);
    while (avr.cycle() < end && Clock::now() < wall_end) {
      Step();
      if (done()) return true;
    }
    return done();
  }
  Avr avr;
  SerialTcpServer server;
};

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(Endpoint, ParsesHostAndPort) {
  EXPECT_EQ(ParseEndpoint("5000").host, "127.0.0.1");
  EXPECT_EQ(ParseEndpoint("5000").port, 5000);
  EXPECT_EQ(ParseEndpoint("0.0.0.0:7").host, "0.0.0.0");
  EXPECT_EQ(ParseEndpoint("0.0.0.0:7").port, 7);
  EXPECT_EQ(ParseEndpoint("[::1]:80").host, "::1");
  EXPECT_THROW(ParseEndpoint("70000"), std::invalid_argument);
  EXPECT_THROW(ParseEndpoint("host:"), std::invalid_argument);
  EXPECT_THROW(ParseEndpoint(":5000"), std::invalid_argument);
  EXPECT_THROW(ParseEndpoint("50x0"), std::invalid_argument);
}

TEST(SerialTcpServer, PortInUseIsAOneLineError) {
  Avr avr(test::FixtureElf("bridge_echo"));
  SerialTcpServer first(avr, {});
  SerialTcpOptions same;
  same.endpoint.port = first.port();
  try {
    SerialTcpServer second(avr, same);
    FAIL() << "bound twice to port " << first.port();
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << message;
    EXPECT_NE(message.find("in use"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

TEST(SerialTcpServer, EchoThroughTheFirmwareAtTheUartByteRate) {
  Rig rig("bridge_echo");
  Client client(rig.server.port());
  ASSERT_TRUE(rig.StepUntil(
      [&] {
        client.Drain();
        return EndsWith(client.received(), "echo ready\r\n");
      },
      0.5));
  EXPECT_EQ(client.received(), "echo ready\r\n") << "connected before the banner: sees all of it";
  EXPECT_EQ(client.Send("hello, mcu"), 10u);
  ASSERT_TRUE(rig.StepUntil(
      [&] {
        client.Drain();
        return EndsWith(client.received(), "HELLO, MCU");
      },
      0.5));

  const auto& log = rig.server.input_log();
  ASSERT_EQ(log.size(), 10u);
  // Serial.begin(115200) at 16 MHz sets U2X0=1, UBRR0=16 (HardwareSerial's
  // (F_CPU / 4 / baud - 1) / 2): a bit is 8 * 17 = 136 cycles, an 8N1
  // frame 10 bits. Frames follow back to back.
  for (std::size_t i = 1; i < log.size(); ++i) {
    EXPECT_EQ((log[i].start_bit - log[i - 1].start_bit).count, 1'360u) << "byte " << i;
    EXPECT_TRUE(log[i].received);
  }
  // All ten arrived in one poll, and the first frame started right away.
  EXPECT_EQ(log.front().arrived, log.back().arrived);
  EXPECT_LE((log.front().start_bit - log.front().arrived).count, 1u);
  EXPECT_EQ(std::string(1, char(log[0].value)), "h");
  EXPECT_EQ(rig.server.stats().bytes_from_clients, 10u);
  EXPECT_EQ(rig.server.stats().bytes_dropped, 0u);
}

TEST(SerialTcpServer, AClientSeesEveryByteSentAfterItConnected) {
  // Polls far apart: a connection completes in the kernel long before the
  // server's next poll, and the firmware sends all the while.
  SerialTcpOptions options;
  options.poll_interval_cycles = 160'000;
  Rig rig("bridge_flood", options);
  rig.StepUntil([] { return false; }, 0.01);
  ASSERT_GT(rig.server.stats().bytes_from_firmware, 0u);
  Client late(rig.server.port());
  // The server looks for new connections at most every 50 us of wall time
  // between polls (the header's contract): wait that long.
  std::this_thread::sleep_for(std::chrono::microseconds(100));
  const std::uint64_t sent_before_connect = rig.server.stats().bytes_from_firmware;
  rig.StepUntil([] { return false; }, 0.05);
  rig.server.Close();
  const std::uint64_t sent_after_connect = rig.server.stats().bytes_from_firmware - sent_before_connect;
  const auto wall_end = Clock::now() + std::chrono::seconds(2);
  while (!late.eof() && Clock::now() < wall_end) late.Drain();
  EXPECT_GT(sent_after_connect, 1'000u);
  EXPECT_EQ(late.received().size(), sent_after_connect);
  EXPECT_EQ(rig.server.stats().bytes_dropped, 0u);
}

TEST(SerialTcpServer, AFloodWithNoClientCostsNoSystemCallPerByte) {
  // 1 Mbaud from boot: one accept() per byte made such a run 5x slower.
  Rig rig("bridge_flood");
  const auto wall_start = Clock::now();
  rig.StepUntil([] { return false; }, 0.2);
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const SerialTcpStats stats = rig.server.stats();
  ASSERT_GT(stats.bytes_from_firmware, 5'000u);
  const double polls = 0.2 * rig.avr.f_cpu_hz() / double(SerialTcpOptions{}.poll_interval_cycles);
  EXPECT_LE(double(stats.accept_attempts), polls + wall_s / 50e-6 + 2.0);
  EXPECT_LT(stats.accept_attempts, stats.bytes_from_firmware / 2);
}

TEST(SerialTcpServer, TwoClientsSeeTheSameOutput) {
  Rig rig("bridge_echo");
  Client a(rig.server.port()), b(rig.server.port());
  const auto both_have = [&](const std::string& tail) {
    a.Drain();
    b.Drain();
    return EndsWith(a.received(), tail) && EndsWith(b.received(), tail);
  };
  ASSERT_TRUE(rig.StepUntil([&] { return both_have("echo ready\r\n"); }, 0.5));
  EXPECT_EQ(rig.server.stats().clients_connected, 2u);
  a.Send("ab");
  ASSERT_TRUE(rig.StepUntil([&] { return both_have("AB"); }, 0.5));
  b.Send("cd");
  ASSERT_TRUE(rig.StepUntil([&] { return both_have("ABCD"); }, 0.5));
  EXPECT_EQ(a.received(), b.received());
  ASSERT_EQ(rig.server.input_log().size(), 4u);
  EXPECT_EQ(rig.server.input_log()[0].source, rig.server.input_log()[1].source);
  EXPECT_NE(rig.server.input_log()[1].source, rig.server.input_log()[2].source);
}

TEST(SerialTcpServer, ClientsComeAndGoMidRun) {
  Rig rig("bridge_echo");
  auto a = std::make_unique<Client>(rig.server.port());
  Client b(rig.server.port());
  ASSERT_TRUE(rig.StepUntil(
      [&] {
        b.Drain();
        return EndsWith(b.received(), "echo ready\r\n");
      },
      0.5));
  a->Close();
  a.reset();
  ASSERT_TRUE(rig.StepUntil([&] { return rig.server.stats().clients_connected == 1; }, 0.1));
  b.Send("x");
  ASSERT_TRUE(rig.StepUntil(
      [&] {
        b.Drain();
        return EndsWith(b.received(), "X");
      },
      0.5));
  // A newcomer sees what is sent from now on, and can talk.
  Client c(rig.server.port());
  ASSERT_TRUE(rig.StepUntil([&] { return rig.server.stats().clients_connected == 2; }, 0.1));
  c.Send("y");
  ASSERT_TRUE(rig.StepUntil(
      [&] {
        c.Drain();
        b.Drain();
        return c.received() == "Y" && EndsWith(b.received(), "XY");
      },
      0.5));
  EXPECT_EQ(rig.server.stats().clients_accepted, 3u);
  rig.server.Close();
  c.Drain();
  rig.StepUntil(
      [&] {
        c.Drain();
        return c.eof();
      },
      0.01, 1.0);
  EXPECT_TRUE(c.eof()) << "the server closes connections at the end";
}

TEST(SerialTcpServer, AClientThatNeverReadsDoesNotStallTheRun) {
  SerialTcpOptions options;
  options.client_queue_bytes = 1024;
  options.socket_send_buffer_bytes = 4096;
  Rig rig("bridge_flood", options);
  Client sleeper(rig.server.port(), 4096);  // never reads
  Client reader(rig.server.port());
  const auto wall_start = Clock::now();
  // The sketch is CPU-bound, not line-bound: at 1 Mbaud a byte takes 160
  // cycles, but formatting each line number (a 32-bit division per digit)
  // leaves ~1260-cycle gaps, so it sends ~45 kB per simulated second. The
  // sleeper can hold at most its 1 kB queue plus its two 4 kB socket
  // buffers, which Linux doubles (17 kB); 1 s of output is over twice that.
  const std::uint64_t sleeper_capacity_bytes = options.client_queue_bytes + 2 * 2 * 4096;
  const Cycles end = FromSeconds(1.0, rig.avr.f_cpu_hz());
  while (rig.avr.cycle() < end && Clock::now() - wall_start < std::chrono::seconds(20)) {
    rig.Step();
    reader.Drain();
  }
  ASSERT_GE(rig.avr.cycle(), end) << "simulation stalled";
  rig.server.Close();
  reader.Drain();
  const SerialTcpStats s = rig.server.stats();
  EXPECT_GT(s.bytes_from_firmware, 2 * sleeper_capacity_bytes);
  // Nor can it beat the line: one 10-bit frame per 160 cycles.
  EXPECT_LE(s.bytes_from_firmware, end.count / 160 + 1);
  const auto dropped = rig.server.dropped_per_client();
  ASSERT_EQ(dropped.size(), 2u);
  EXPECT_GT(dropped[0], 0u) << "the sleeper's oldest bytes are dropped";
  EXPECT_EQ(dropped[1], 0u) << "the reader loses nothing";
  EXPECT_EQ(s.bytes_dropped, dropped[0]);
  EXPECT_EQ(reader.received().size(), s.bytes_from_firmware);
  EXPECT_EQ(reader.received().rfind("line 0\r\n", 0), 0u);
}

TEST(SerialTcpServer, AnInputFloodIsBoundedByTheQueue) {
  SerialTcpOptions options;
  options.input_queue_bytes = 256;
  Rig rig("bridge_echo", options);
  Client flooder(rig.server.port());
  const std::string chunk(8192, 'z');
  std::size_t sent = 0;
  for (int step = 0; step < 200; ++step) {
    sent += flooder.Send(chunk);
    rig.Step();
    flooder.Drain();
    const SerialTcpStats s = rig.server.stats();
    // What the server took from the socket is at most what it fed to the
    // UART plus one queue's worth.
    ASSERT_LE(s.bytes_from_clients, rig.server.input_log().size() + options.input_queue_bytes);
  }
  // The UART takes 1360 cycles a byte: 200 steps of 1600 cycles is ~235
  // bytes, so the kernel held the rest and pushed back on the sender.
  EXPECT_GT(sent, rig.server.stats().bytes_from_clients + 10'000);
  EXPECT_NEAR(double(rig.server.input_log().size()), 200.0 * 1600.0 / 1360.0, 3.0);
}

}  // namespace
}  // namespace cosim::bridge
