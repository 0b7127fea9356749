#pragma once
// The pendulum firmware in the emulator with its default wiring, and the
// stimuli the tests need: encoder edges at chosen cycles, sonar echoes, serial
// input, the firmware's telemetry parsed back, its globals read by ELF symbol.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/elf_symbols.h"
#include "cosim/uart_capture.h"
#include "sonar_echo.h"

namespace cosim::test {

// The firmware's default pins (firmware/pendulum/src/config.h).
struct PendulumPins {
  static constexpr char kEncoderPort = 'E';
  static constexpr int kEncoderA = 4;  // pin 2
  static constexpr int kEncoderB = 5;  // pin 3
  static constexpr char kEnaPort = 'E';
  static constexpr int kEna = 3;  // pin 5, OC3A
  static constexpr char kBridgePort = 'A';
  static constexpr int kIn1 = 0;   // pin 22
  static constexpr int kIn2 = 1;   // pin 23
  static constexpr int kTrig = 2;  // pin 24
  static constexpr int kEcho = 3;  // pin 25
};

struct TelemetryLine {
  Cycles cycle;  // when its first byte left the UART
  long ms;
  long angle_pulses;
  double position_cm;
  double position_setpoint_cm;
  double angle_setpoint_pulses;
  long output;
  char state;
};

inline constexpr std::uint32_t kFcpuHz = 16'000'000;
inline constexpr Cycles Ms(double ms) { return Cycles{std::uint64_t(ms * kFcpuHz / 1000.0 + 0.5)}; }
inline constexpr Cycles Us(double us) { return Cycles{std::uint64_t(us * kFcpuHz / 1e6 + 0.5)}; }

class PendulumRig {
 public:
  PendulumRig();

  Avr& avr() { return *avr_; }
  SonarEcho& sonar() { return *sonar_; }
  const ElfSymbols& symbols() const { return symbols_; }

  void RunUntil(Cycles until);
  void RunFor(Cycles duration) { RunUntil(avr_->cycle() + duration); }

  // One quadrature step (one x4 count): +1 is B leading A (anticlockwise).
  void EncoderStep(int direction);
  // `steps` steps of `direction`, one every `spacing`, starting now.
  void EncoderSteps(int steps, int direction, Cycles spacing);

  // How often an encoder input was found at another level than the one driven
  // onto it. The firmware keeps both pins inputs with pull-ups; a pull-up must
  // not win over an external driver, so a non-zero count is the emulator's fault
  // (stock simavr re-applies pull-ups on every port write). Throws if the
  // firmware made an encoder pin an output, which would be the firmware's fault.
  int DrivenInputOverrides();

  // Queues a line (plus '\n') into UART0's receiver; bytes arrive at the baud rate.
  void SendLine(const std::string& line);

  // Reads a 4-byte little-endian global from SRAM by its ELF symbol.
  std::int32_t ReadInt32(const std::string& symbol) const;

  std::string text() const { return uart_->text(); }
  std::vector<TelemetryLine> Telemetry() const;
  std::optional<TelemetryLine> LastTelemetry() const;
  // Lines (without CR/LF) that begin with `prefix`, in order.
  std::vector<std::string> LinesStartingWith(const std::string& prefix) const;

 private:
  std::unique_ptr<Avr> avr_;
  std::unique_ptr<UartCapture> uart_;
  std::unique_ptr<SonarEcho> sonar_;
  ElfSymbols symbols_;
  void CheckDrivenInputs();

  int gray_index_;  // position of (A, B) in the Gray order 00, 01, 11, 10
  int overrides_ = 0;
};

// The ELF the build produced for firmware/pendulum.
std::filesystem::path PendulumElf();

}  // namespace cosim::test
