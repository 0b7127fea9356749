// `cosim run` with --profile, --serial-tcp and --gdb, as a user runs it: the
// built binary on scenario files, its output files, a TCP client over
// loopback and avr-gdb in batch mode. Every wait is bounded.
#include <fcntl.h>

#include <gtest/gtest.h>

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <boost/asio.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "child_process.h"
#include "fixture_path.h"

namespace cosim::test {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr auto kRunTimeout = 30s;  // a run here takes well under 10 s

// A fresh directory per test, removed afterwards unless the test failed
// (then its scenario, outputs and the children's stdout/stderr stay).
struct TestDir {
  TestDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = fs::temp_directory_path() / ("cosim_app_debug_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TestDir() {
    if (!::testing::Test::HasFailure()) {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  }
  operator const fs::path&() const { return path; }
  fs::path operator/(const std::string& name) const { return path / name; }
  fs::path path;
};

fs::path WriteScenario(const fs::path& dir, const std::string& name, const fs::path& firmware,
                       const std::string& duration, const std::string& rest = "") {
  const fs::path path = dir / (name + ".yaml");
  // The paper firmware's pins unless `rest` names its own wiring.
  const bool wired = rest.find("wiring:") != std::string::npos;
  std::ofstream(path) << "name: " << name << "\nfirmware: " << firmware.string() << "\nduration: " << duration << "\n"
                      << (wired ? "" : "wiring: default\n") << rest;
  return path;
}

std::vector<std::string> Cosim(const fs::path& scenario, const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> argv = {COSIM_EXE, "run", scenario.string(), "--out", out.string(), "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// A port nobody listens on now (the kernel's choice; free again when this returns).
std::uint16_t FreePort() {
  asio::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return acceptor.local_endpoint().port();
}

std::size_t CountLines(const std::string& text, const std::string& line) {
  std::size_t n = 0;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) n += l == line;
  return n;
}

// --- --profile ---------------------------------------------------------------

// The profiler's encoder check in the firmware's own convention: an
// Arduino-style x1 decoder (RISING on A, digitalRead of B, zero at power-on)
// swinging from power-on, edges going out before setup() attaches its
// interrupt, is exact; nothing is reported lost before it first counts.
TEST(CosimRunProfile, EncoderCheckFitsAnX1DecoderAndWaitsForItsFirstCount) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "x1", FixtureElf("enc_x1_rising"), "1.5 s",
                                          "initial: {theta: 140 deg}\n"
                                          "recording: {encoder_counter_symbol: pulses}\n");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      out, m,
      std::regex(R"(encoder: (\d+) edges sent, .*; x1, sign \+1, zero 0 \(fitted\): exact at all (\d+) settled)")))
      << out;
  EXPECT_GT(std::stoul(m[1]), 1000u);
  EXPECT_EQ(out.find("first lost edge"), std::string::npos) << out;
}

// A correct x4 decoder behind 1.5 ms with interrupts off: exact while a slow
// hand turns the pendulum, edges lost once it swings free (released at 1.6 s).
TEST(CosimRunProfile, EncoderCheckFindsTheFirstLostEdgeOfALateCountingFirmware) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "lossy", FixtureElf("enc_x4_lossy"), "3 s",
                                          "sensors: {hand: {max_rate: 0.5 rad/s}}\n"
                                          "recording: {encoder_counter_symbol: steps}\n"
                                          "steps:\n"
                                          "  - {at: 0 s, hold: 180 deg}\n"
                                          "  - {at: 0.05 s, hold: 140 deg}\n"
                                          "  - {at: 1.6 s, release: }\n");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  EXPECT_NE(out.find("x4, sign +1, zero 0 (fitted)"), std::string::npos) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(first lost edge: #(\d+) at ([0-9.]+) s)"))) << out;
  EXPECT_GT(std::stod(m[2]), 1.6) << "lost only once released";
}

TEST(CosimRunProfile, TableJsonAndOneVcdSignalPerVector) {
  const TestDir dir;
  // The paper firmware with the pendulum swung by hand once it has booted:
  // encoder edges on INT4/INT5 at 1200 edges/s (the hand's half a turn per
  // second, 2400 counts a turn).
  const fs::path scenario = WriteScenario(dir, "swing", FirmwareFile("pendulum/pendulum_firmware.elf"), "1 s",
                                          "initial: {theta: 180 deg}\n"
                                          "steps:\n"
                                          "  - {at: 0 s, hold: 180 deg}\n"
                                          "  - {at: 0.05 s, hold: 60 deg}\n"
                                          "  - {at: 0.5 s, hold: -60 deg}\n");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile", "--vcd"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  EXPECT_NE(out.find("INT4          __vector_5"), std::string::npos) << out;
  EXPECT_NE(out.find("TIMER0_OVF"), std::string::npos) << out;
  EXPECT_NE(out.find("longest with interrupts disabled"), std::string::npos) << out;
  // Not the sonar TRIG pin: held by hand, the paper firmware does not
  // balance, and its steadiest main-line activity is the 50 Hz telemetry
  // print (a call inside main, where loop() is inlined).
  EXPECT_EQ(out.find("control loop (PA2 rising edges)"), std::string::npos) << out;
  EXPECT_NE(out.find("why this source: "), std::string::npos) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(encoder: (\d+) edges sent, .*exact at all (\d+) settled)")))
      << out;
  EXPECT_GT(std::stoul(m[1]), 500u) << "the hand swings the pendulum";

  const std::string json = ReadFile(dir / "out" / "swing.profile.json");
  ASSERT_TRUE(
      std::regex_search(json, m, std::regex(R"("name":"INT4","handler":"__vector_5","raised":(\d+),"count":(\d+))")))
      << json;
  const std::size_t int4_runs = std::stoul(m[2]);
  EXPECT_GT(int4_runs, 250u);

  // GTKWave: the ISR signal rises once per INT4 handler run.
  const std::string vcd = ReadFile(dir / "out" / "swing.vcd");
  ASSERT_TRUE(std::regex_search(vcd, m, std::regex(R"(\$var wire 1 (\S+) isr_INT4 \$end)"))) << vcd.substr(0, 2000);
  const std::string code = m[1];
  EXPECT_EQ(CountLines(vcd, "1" + code), int4_runs);
  EXPECT_EQ(CountLines(vcd, "0" + code), int4_runs + 1) << "low at the start and after each run";
  EXPECT_NE(vcd.find(" isr_TIMER0_OVF $end"), std::string::npos);
}

TEST(CosimRunProfile, ASpinBeyondTheDecodersLimitReportsTheFirstLostEdge) {
  const TestDir dir;
  // The digitalRead x4 decoder (a ~300-cycle ISR per edge) counts A-leads-B
  // up, so its wires go to the other pins; it starts from 0. A 70 N push
  // at the tip swings the pendulum round at up to ~65 000 edges/s.
  const fs::path scenario = WriteScenario(dir, "spin", FixtureElf("profile_encoder"), "0.3 s",
                                          "wiring: {encoder_a: 3, encoder_b: 2, motor_ena: 5, motor_in1: 22, "
                                          "motor_in2: 23, sonar_trig: 24, sonar_echo: 25}\n"
                                          "sensors: {encoder: {power_on_count: 0}}\n"
                                          "initial: {theta: 180 deg}\n"
                                          "steps:\n"
                                          "  - {at: 0 s, hold: 180 deg}\n"
                                          "  - {at: 0.1 s, release: }\n"
                                          "  - {at: 0.1 s, disturb: {force: 70 N, duration: 0.2 s, point: tip}}\n");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      out, m,
      std::regex(R"(first lost edge: #(\d+) at ([0-9.]+) s, edge rate then (\d+) edges/s \(interval (\d+) cycles\))")))
      << out;
  EXPECT_GT(std::stod(m[2]), 0.1) << "lost only once pushed";
  const std::uint64_t interval = std::stoull(m[4]);
  // An edge cannot be lost while the next comes after its ISR has run, even
  // behind the Timer0 tick: the JSON's INT4 duration, plus entry and Timer0.
  const std::string json = ReadFile(dir / "out" / "spin.profile.json");
  EXPECT_NE(json.find("\"miscounted\":true"), std::string::npos);
  ASSERT_TRUE(std::regex_search(
      json, m,
      std::regex(
          R"("name":"INT4".*?"duration":\{"count":\d+,"min_cycles":\d+,"mean_cycles":[0-9.e+]+,"p99_cycles":\d+,"max_cycles":(\d+))")))
      << json.substr(0, 1500);
  const std::uint64_t int4_cycles = std::stoull(m[1]);
  EXPECT_GT(int4_cycles, 250u) << "digitalRead twice in the handler";
  EXPECT_LE(interval, int4_cycles + 8 + 120) << "8: the entry; 120: a Timer0 tick that delays it";
  EXPECT_GT(interval, 8u);
}

TEST(CosimRunProfile, LoopTimingFromAFunctionsEntries) {
  const TestDir dir;
  const fs::path elf = FirmwareFile("pendulum/pendulum_firmware.elf");
  const fs::path scenario = WriteScenario(dir, "loop", elf, "200 ms");
  // Arduino's main() calls serialEventRun() after every pass of loop().
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile", "--profile-loop", "serialEventRun"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  std::smatch m;
  const std::string out = run.out();
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(control loop \(entries into serialEventRun\): (\d+) periods)")))
      << out;
  EXPECT_GT(std::stoul(m[1]), 100u);
  EXPECT_NE(ReadFile(dir / "out" / "loop.profile.json").find("\"source\":\"entries into serialEventRun\""),
            std::string::npos);

  ChildProcess bad(Cosim(scenario, dir / "bad", {"--profile", "--profile-loop", "NoSuchFunction"}), dir / "bad");
  EXPECT_EQ(bad.Wait(kRunTimeout), 2);
  EXPECT_NE(bad.err().find("--profile-loop: the firmware has no function or variable 'NoSuchFunction'"),
            std::string::npos)
      << bad.err();
}

// The loop's period and execution time from the table's lines.
struct LoopLines {
  std::string source;
  double hz = 0;
  std::uint64_t with_min = 0, with_p99 = 0, with_max = 0, without_min = 0, without_max = 0;
  double with_mean = 0;
  std::uint64_t interrupted = 0, calls = 0;
};

LoopLines ParseLoop(const std::string& out) {
  LoopLines l;
  std::smatch m;
  if (std::regex_search(
          out, m,
          std::regex(R"(control loop \((.*)\): \d+ periods, mean [0-9.]+ cycles \([0-9.]+ us, ([0-9.]+) Hz\))"))) {
    l.source = m[1];
    l.hz = std::stod(m[2]);
  }
  if (std::regex_search(out, m, std::regex(R"(over (\d+) calls)"))) l.calls = std::stoull(m[1]);
  if (std::regex_search(out, m,
                        std::regex(R"(with ISRs   : min (\d+) / mean ([0-9.]+) / p99 (\d+) / max (\d+) cycles)"))) {
    l.with_min = std::stoull(m[1]);
    l.with_mean = std::stod(m[2]);
    l.with_p99 = std::stoull(m[3]);
    l.with_max = std::stoull(m[4]);
  }
  if (std::regex_search(out, m, std::regex(R"(without ISRs: min (\d+) / mean [0-9.]+ / p99 \d+ / max (\d+) cycles)"))) {
    l.without_min = std::stoull(m[1]);
    l.without_max = std::stoull(m[2]);
  }
  if (std::regex_search(out, m, std::regex(R"((\d+) calls interrupted by an ISR)"))) l.interrupted = std::stoull(m[1]);
  return l;
}

// Issue 15: a firmware whose loop is a 200 Hz Timer3 handler (and whose
// sonar TRIG pin never moves) was reported at the TRIG pin's rate.
TEST(CosimRunProfile, FindsATimerDrivenLoopFromItsIsr) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "rig", FixtureElf("foreign_rig"), "2 s",
                                          "wiring: {encoder_a: 18, encoder_b: 19, motor_ena: 11, motor_in1: 24, "
                                          "motor_in2: 25, sonar_trig: 30, sonar_echo: 31}\n");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  const LoopLines l = ParseLoop(out);
  EXPECT_EQ(l.source, "TIMER3_COMPA ISR, __vector_32") << out;
  EXPECT_NEAR(l.hz, 200.0, 2.0) << out;
  EXPECT_NE(out.find("why this source: the only timer ISR entered at a steady period"), std::string::npos) << out;
  // Its execution is the ISR table's duration of TIMER3_COMPA.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      out, m,
      std::regex(
          R"(TIMER3_COMPA +__vector_32 +(\d+) \| +\d+ +[0-9.]+ +\d+ +\d+ cy \| +(\d+) +[0-9.]+ +\d+ +(\d+) cy)")))
      << out;
  EXPECT_EQ(l.calls, std::stoull(m[1]));
  EXPECT_EQ(l.with_min, std::stoull(m[2]));
  EXPECT_EQ(l.with_max, std::stoull(m[3]));
  const std::string json = ReadFile(dir / "out" / "rig.profile.json");
  EXPECT_NE(json.find("\"source\":\"TIMER3_COMPA ISR, __vector_32\",\"found\":true"), std::string::npos) << json;
}

TEST(CosimRunProfile, FindsAMillisDrivenLoopFromTheStepItCalls) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "ml", FixtureElf("millis_loop"), "3 s");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  const LoopLines l = ParseLoop(out);
  EXPECT_EQ(l.source.rfind("entries into controlStep, called from main+0x", 0), 0u) << out;
  EXPECT_NEAR(l.hz, 200.0, 2.0) << "a 5 ms millis() deadline\n" << out;
  EXPECT_NE(out.find("no timer ISR ran at a steady period but TIMER0_OVF (the Arduino core's millis() tick)"),
            std::string::npos)
      << out;
  // The 4 Hz status print does more per call but is not the loop.
  EXPECT_NE(out.find("also periodic: printStatus"), std::string::npos) << out;
  EXPECT_EQ(l.without_min, 20'027u) << "20000 cycles of delay + 27 (call_tracker_test.cpp)";
}

TEST(CosimRunProfile, ExecutionTimeOfANamedFunction) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "named", FixtureElf("millis_loop"), "1 s");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile", "--profile-loop", "controlStep"}), dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string out = run.out();
  const LoopLines l = ParseLoop(out);
  EXPECT_EQ(l.source, "entries into controlStep") << out;
  EXPECT_NE(out.find("why this source: named with --profile-loop"), std::string::npos) << out;
  EXPECT_NEAR(l.hz, 200.0, 2.0) << out;
  EXPECT_NEAR(double(l.calls), 200.0, 2.0) << out;
  EXPECT_GT(l.with_min, 0u);
  EXPECT_LE(double(l.with_min), l.with_mean);
  EXPECT_LE(l.with_mean, double(l.with_p99));
  EXPECT_LE(l.with_p99, l.with_max);
  // The code's 20027 cycles, plus one Timer0 tick (~100 cycles) inside every call.
  EXPECT_EQ(l.without_min, 20'027u);
  EXPECT_EQ(l.without_max, 20'027u);
  EXPECT_GT(l.with_min, 20'027u + 50);
  EXPECT_LT(l.with_max, 20'027u + 400);
  EXPECT_EQ(l.interrupted, l.calls);
  const std::string json = ReadFile(dir / "out" / "named.profile.json");
  EXPECT_NE(json.find("\"execution\":{\"isrs_inside_included\":true,\"with_isrs\":{\"count\":"), std::string::npos)
      << json;
}

TEST(CosimRunProfile, NotForTheModelController) {
  const TestDir dir;
  ChildProcess run(Cosim(SourceFile("scenarios/paper/fig05_07_step_10cm.yaml"), dir / "out", {"--profile"}),
                   dir / "cosim");
  EXPECT_EQ(run.Wait(kRunTimeout), 2);
  EXPECT_NE(run.err().find("runs the model controller"), std::string::npos) << run.err();
}

// A HEX (what the IDE exports): vectors named from the chip's table, their
// VCD wires from the HEX's jump table, and what needs the ELF listed once.
TEST(CosimRunProfile, WorksOnAHexWithTheChipsVectorNames) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "hex", FixtureHex("hello"), "100 ms", "recording: {vcd: true}\n");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile", "--json", (dir / "out" / "summary.json").string()}),
                   dir / "cosim");
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  const std::string profile = ReadFile(dir / "out" / "hex.profile.json");
  EXPECT_NE(profile.find("\"name\":\"TIMER0_OVF\",\"handler\":null"), std::string::npos) << profile;
  const std::string vcd = ReadFile(dir / "out" / "hex.vcd");
  EXPECT_NE(vcd.find("isr_TIMER0_OVF"), std::string::npos) << "millis()'s ISR has its own slot in the table";
  EXPECT_NE(vcd.find("isr_USART0_UDRE"), std::string::npos);
  EXPECT_EQ(vcd.find("isr_INT0"), std::string::npos) << "unused vectors share __bad_interrupt";
  const std::string summary = ReadFile(dir / "out" / "summary.json");
  const auto at = summary.find("\"needs_elf\": [");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"needs_elf\"", at + 1), std::string::npos) << "listed once";
  EXPECT_NE(summary.find("the encoder counter check", at), std::string::npos) << summary;
}

TEST(CosimRunProfile, ProfileLoopByNameNeedsAnElf) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "hex", FixtureHex("hello"), "10 ms");
  ChildProcess run(Cosim(scenario, dir / "out", {"--profile", "--profile-loop", "loop"}), dir / "cosim");
  EXPECT_EQ(run.Wait(kRunTimeout), 2);
  EXPECT_NE(run.err().find("--profile-loop loop needs the firmware as an ELF"), std::string::npos) << run.err();
}

// --- --serial-tcp ------------------------------------------------------------

// Connects, retrying while the child starts; false after `timeout`.
bool ConnectWithin(tcp::socket& socket, std::uint16_t port, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    boost::system::error_code ec;
    if (socket.is_open()) socket.close(ec);
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), ec);
    if (!ec) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// Reads what arrives until `done(received)` or `timeout`.
template <typename Done>
bool ReadUntil(tcp::socket& socket, std::string& received, Done done, std::chrono::milliseconds timeout) {
  socket.non_blocking(true);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done(received) && std::chrono::steady_clock::now() < deadline) {
    char buffer[512];
    boost::system::error_code ec;
    const std::size_t n = socket.read_some(asio::buffer(buffer), ec);
    if (!ec) {
      received.append(buffer, n);
    } else if (ec == asio::error::would_block) {
      std::this_thread::sleep_for(5ms);
    } else {
      break;  // closed
    }
  }
  return done(received);
}

TEST(CosimRunSerialTcp, TypingIntoARealtimeRunIsEchoedAndLogged) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "echo", FixtureElf("bridge_echo"), "1.5 s");
  const std::uint16_t port = FreePort();
  ChildProcess run(Cosim(scenario, dir / "out", {"--serial-tcp", "127.0.0.1:" + std::to_string(port), "--realtime"}),
                   dir / "cosim");
  asio::io_context io;
  tcp::socket client(io);
  ASSERT_TRUE(ConnectWithin(client, port, 5s)) << run.err();
  boost::system::error_code ec;
  asio::write(client, asio::buffer(std::string("abc")), ec);
  ASSERT_FALSE(ec) << ec.message();
  std::string received;
  EXPECT_TRUE(ReadUntil(
      client, received, [](const std::string& r) { return r.find("ABC") != std::string::npos; }, 5s))
      << received;
  // The server closes the connection when the run ends.
  EXPECT_FALSE(ReadUntil(
      client, received, [](const std::string&) { return false; }, 5s));
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  EXPECT_NE(run.err().find("serial: UART0 on tcp 127.0.0.1:" + std::to_string(port)), std::string::npos) << run.err();
  EXPECT_NE(run.out().find("serial tcp      1 clients, 3 bytes from them"), std::string::npos) << run.out();

  // The bytes went in with their cycles: the serial log has the line, the
  // TCP log each byte, its frames one 115200-baud byte time (1360 cycles) apart.
  const std::string log = ReadFile(dir / "out" / "echo.serial.log");
  EXPECT_TRUE(std::regex_search(log, std::regex(R"(\n\d+ \d+\.\d+ >fw abc\n)"))) << log;
  const std::string tcp_log = ReadFile(dir / "out" / "echo.serial_tcp.log");
  const std::regex record(R"((\d+) (\d+) 0x6[123] 0 1)");  // 'a', 'b', 'c' from client 0, received
  std::vector<std::uint64_t> start_bits;
  for (auto it = std::sregex_iterator(tcp_log.begin(), tcp_log.end(), record); it != std::sregex_iterator(); ++it) {
    start_bits.push_back(std::stoull((*it)[2]));
  }
  ASSERT_EQ(start_bits.size(), 3u) << tcp_log;
  EXPECT_EQ(start_bits[1] - start_bits[0], 1360u);
  EXPECT_EQ(start_bits[2] - start_bits[1], 1360u);

  // The log replays the run exactly, flat out and with no client.
  ChildProcess replay(
      Cosim(scenario, dir / "replay", {"--serial-replay", (dir / "out" / "echo.serial_tcp.log").string()}),
      dir / "replay");
  ASSERT_EQ(replay.Wait(kRunTimeout), 0) << replay.out() << replay.err();
  EXPECT_NE(replay.out().find("serial replay   3 bytes sent again"), std::string::npos) << replay.out();
  EXPECT_EQ(ReadFile(dir / "replay" / "echo.serial.log"), log);
  EXPECT_EQ(ReadFile(dir / "replay" / "echo.csv"), ReadFile(dir / "out" / "echo.csv"));
}

TEST(CosimRunSerialTcp, AMalformedReplayLogNamesItsLine) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "echo", FixtureElf("bridge_echo"), "10 ms");
  std::ofstream(dir / "bad.log") << "# arrived_cycle start_bit_cycle byte client received\n100 101 0x61 0 1\n200 x\n";
  ChildProcess run(Cosim(scenario, dir / "out", {"--serial-replay", (dir / "bad.log").string()}), dir / "cosim");
  EXPECT_EQ(run.Wait(kRunTimeout), 2);
  EXPECT_NE(run.err().find((dir / "bad.log").string() + ":3: expected"), std::string::npos) << run.err();
}

TEST(CosimRunSerialTcp, PortInUseIsAOneLineError) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "echo", FixtureElf("bridge_echo"), "10 ms");
  asio::io_context io;
  tcp::acceptor taken(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  const std::string port = std::to_string(taken.local_endpoint().port());
  ChildProcess run(Cosim(scenario, dir / "out", {"--serial-tcp", port}), dir / "cosim");
  EXPECT_EQ(run.Wait(kRunTimeout), 2);
  const std::string err = run.err();
  EXPECT_NE(err.find("--serial-tcp 127.0.0.1:" + port + ": "), std::string::npos) << err;
  EXPECT_NE(err.find("in use"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir / "out" / "echo.csv")) << "nothing run, nothing written";
}

TEST(CosimRunSerialTcp, BadEndpointIsRejected) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "echo", FixtureElf("bridge_echo"), "10 ms");
  ChildProcess run(Cosim(scenario, dir / "out", {"--serial-tcp", "localhost:70000"}), dir / "cosim");
  EXPECT_EQ(run.Wait(kRunTimeout), 2);
  EXPECT_NE(run.err().find("port must be a number in 0..65535, got '70000'"), std::string::npos) << run.err();
}

// --- --gdb -------------------------------------------------------------------

TEST(CosimRunGdb, BreakReadAGlobalContinueWithTimeFrozen) {
  if (std::string(AVR_GDB_EXE).empty()) GTEST_SKIP() << "avr-gdb not installed (Debian package gdb-avr)";
  const TestDir dir;
  const fs::path elf = FixtureElf("gdb_target");
  const fs::path scenario = WriteScenario(dir, "gdb", elf, "50 ms");
  const std::uint16_t port = FreePort();
  ChildProcess run(Cosim(scenario, dir / "halted", {"--gdb", std::to_string(port)}), dir / "cosim");
  // avr-gdb retries the connection itself for a while; wait until the stub
  // listens so that a slow start cannot make it give up.
  const auto listen_deadline = std::chrono::steady_clock::now() + 5s;
  while (run.err().find("gdb: waiting for avr-gdb") == std::string::npos &&
         std::chrono::steady_clock::now() < listen_deadline) {
    std::this_thread::sleep_for(20ms);
  }
  // Break at Tick(), read its counter, step over the line that increments
  // it and read it again, step one instruction, continue to the next tick,
  // stand still for a while of wall time, then let the run finish.
  ChildProcess gdb({AVR_GDB_EXE,
                    "-batch",
                    "-nx",
                    "-ex",
                    "target remote 127.0.0.1:" + std::to_string(port),
                    "-ex",
                    "break Tick",
                    "-ex",
                    "continue",
                    "-ex",
                    "print tick_count",
                    "-ex",
                    "next",
                    "-ex",
                    "print tick_count",
                    "-ex",
                    "stepi",
                    "-ex",
                    "continue",
                    "-ex",
                    "print tick_count",
                    "-ex",
                    "delete",
                    "-ex",
                    "shell sleep 0.3",
                    "-ex",
                    "continue",
                    elf.string()},
                   dir / "gdb");
  const auto gdb_rc = gdb.Wait(20s);
  const std::string gdb_out = gdb.out();
  ASSERT_TRUE(gdb_rc.has_value()) << "avr-gdb did not finish\n" << gdb_out << gdb.err();
  EXPECT_NE(gdb_out.find("Breakpoint 1, Tick ()"), std::string::npos) << gdb_out << gdb.err();
  EXPECT_NE(gdb_out.find("$1 = 0\n"), std::string::npos) << gdb_out;
  EXPECT_NE(gdb_out.find("$2 = 1\n"), std::string::npos) << gdb_out;
  EXPECT_NE(gdb_out.find("$3 = 1\n"), std::string::npos) << "the next tick, before its increment\n" << gdb_out;
  ASSERT_EQ(run.Wait(kRunTimeout), 0) << run.out() << run.err();
  EXPECT_NE(run.out().find("outcome         completed"), std::string::npos) << run.out();
  // simavr's GDB run calls its interpreter itself: the summary says so.
  EXPECT_NE(run.out().find("core            reference: not the fast core: simavr's GDB stub runs its own interpreter"),
            std::string::npos)
      << run.out();

  // Halting moved nothing: the same run without a debugger (so on the fast
  // core) writes the same serial log (every line stamped with its cycle) and
  // the same samples.
  ChildProcess plain(Cosim(scenario, dir / "plain", {}), dir / "plain");
  ASSERT_EQ(plain.Wait(kRunTimeout), 0) << plain.err();
  EXPECT_NE(plain.out().find("core            fast\n"), std::string::npos) << plain.out();
  const std::string halted_log = ReadFile(dir / "halted" / "gdb.serial.log");
  EXPECT_NE(halted_log.find(" fw> 40\n"), std::string::npos) << halted_log;
  EXPECT_EQ(halted_log, ReadFile(dir / "plain" / "gdb.serial.log"));
  EXPECT_EQ(ReadFile(dir / "halted" / "gdb.csv"), ReadFile(dir / "plain" / "gdb.csv"));
}

TEST(CosimRunGdb, PortInUseIsAOneLineError) {
  const TestDir dir;
  const fs::path scenario = WriteScenario(dir, "gdb", FixtureElf("gdb_target"), "10 ms");
  asio::io_context io;
  tcp::acceptor taken(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  const std::string port = std::to_string(taken.local_endpoint().port());
  ChildProcess run(Cosim(scenario, dir / "out", {"--gdb", port}), dir / "cosim");
  EXPECT_EQ(run.Wait(kRunTimeout), 2);
  EXPECT_NE(run.err().find("--gdb 127.0.0.1:" + port + ": "), std::string::npos) << run.err();
  EXPECT_NE(run.err().find("in use"), std::string::npos) << run.err();
}

}  // namespace
}  // namespace cosim::test
