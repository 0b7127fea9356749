#include "pendulum_rig.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_io.h>
}

#include "fixture_path.h"

namespace cosim::test {

namespace {
// (A, B) levels at each Gray index.
constexpr bool kGrayA[4] = {false, false, true, true};
constexpr bool kGrayB[4] = {false, true, true, false};
}  // namespace

std::filesystem::path PendulumElf() { return FirmwareFile("pendulum/pendulum_firmware.elf"); }

PendulumRig::PendulumRig()
    : avr_(std::make_unique<Avr>(PendulumElf())),
      uart_(std::make_unique<UartCapture>(*avr_)),
      sonar_(std::make_unique<SonarEcho>(*avr_, PendulumPins::kBridgePort, PendulumPins::kTrig,
                                         PendulumPins::kBridgePort, PendulumPins::kEcho)),
      symbols_(ElfSymbols::Read(PendulumElf())),
      gray_index_(2) {
  // An open-collector encoder with its transistors off reads high: (1, 1).
  avr_->DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderA, true);
  avr_->DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderB, true);
}

void PendulumRig::RunUntil(Cycles until) {
  const int state = avr_->RunUntil(until);
  if (state == cpu_Crashed)
    throw std::runtime_error("firmware crashed at cycle " + std::to_string(avr_->cycle().count));
}

void PendulumRig::CheckDrivenInputs() {
  // ATmega2560 register summary: DDRE is I/O 0x0D, data address 0x2D.
  constexpr std::uint16_t kDdre = 0x2D;
  const std::uint8_t ddre = avr_->raw()->data[kDdre];
  if (ddre & ((1u << PendulumPins::kEncoderA) | (1u << PendulumPins::kEncoderB))) {
    throw std::runtime_error("the firmware configured an encoder pin as an output");
  }
  const bool a = avr_->PinIrq(PendulumPins::kEncoderPort, PendulumPins::kEncoderA)->value != 0;
  const bool b = avr_->PinIrq(PendulumPins::kEncoderPort, PendulumPins::kEncoderB)->value != 0;
  if (a != kGrayA[gray_index_] || b != kGrayB[gray_index_]) {
    ++overrides_;
    // Put the driven levels back, as a real driver would have held them.
    avr_->DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderA, kGrayA[gray_index_]);
    avr_->DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderB, kGrayB[gray_index_]);
  }
}

int PendulumRig::DrivenInputOverrides() {
  CheckDrivenInputs();
  return overrides_;
}

void PendulumRig::EncoderStep(int direction) {
  CheckDrivenInputs();
  const int next = (gray_index_ + (direction > 0 ? 1 : 3)) % 4;
  if (kGrayA[next] != kGrayA[gray_index_]) {
    avr_->DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderA, kGrayA[next]);
  } else {
    avr_->DrivePin(PendulumPins::kEncoderPort, PendulumPins::kEncoderB, kGrayB[next]);
  }
  gray_index_ = next;
}

void PendulumRig::EncoderSteps(int steps, int direction, Cycles spacing) {
  Cycles at = avr_->cycle();
  for (int i = 0; i < steps; ++i) {
    RunUntil(at);
    EncoderStep(direction);
    at += spacing;
  }
}

void PendulumRig::SendLine(const std::string& line) {
  avr_irq_t* input = avr_io_getirq(avr_->raw(), AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  for (char c : line + "\n") avr_raise_irq(input, std::uint8_t(c));
}

std::int32_t PendulumRig::ReadInt32(const std::string& symbol) const {
  const auto sym = symbols_.Find(symbol);
  if (!sym) throw std::runtime_error("pendulum firmware has no symbol " + symbol);
  const std::uint32_t address = sym->address;  // ElfSymbols gives data symbols as SRAM addresses
  if (sym->is_function || sym->size_bytes != 4 || address + 4 > avr_->raw()->ramend + 1u) {
    throw std::runtime_error("pendulum firmware symbol " + symbol + " is not a 4-byte variable");
  }
  const std::uint8_t* data = avr_->raw()->data;
  return std::int32_t(std::uint32_t(data[address]) | std::uint32_t(data[address + 1]) << 8 |
                      std::uint32_t(data[address + 2]) << 16 | std::uint32_t(data[address + 3]) << 24);
}

std::vector<std::string> PendulumRig::LinesStartingWith(const std::string& prefix) const {
  std::vector<std::string> lines;
  std::istringstream in(uart_->text());
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  }
  return lines;
}

std::vector<TelemetryLine> PendulumRig::Telemetry() const {
  std::vector<TelemetryLine> lines;
  const auto& bytes = uart_->bytes();
  std::size_t start = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i].value != '\n') continue;
    std::string line;
    for (std::size_t j = start; j < i; ++j) line += char(bytes[j].value);
    const Cycles cycle = bytes[start].cycle;
    start = i + 1;
    if (line.rfind("T,", 0) != 0) continue;
    TelemetryLine t{};
    char state = 0;
    if (std::sscanf(line.c_str(), "T,%ld,%ld,%lf,%lf,%lf,%ld,%c", &t.ms, &t.angle_pulses, &t.position_cm,
                    &t.position_setpoint_cm, &t.angle_setpoint_pulses, &t.output, &state) == 7) {
      t.cycle = cycle;
      t.state = state;
      lines.push_back(t);
    }
  }
  return lines;
}

std::optional<TelemetryLine> PendulumRig::LastTelemetry() const {
  auto lines = Telemetry();
  if (lines.empty()) return std::nullopt;
  return lines.back();
}

}  // namespace cosim::test
