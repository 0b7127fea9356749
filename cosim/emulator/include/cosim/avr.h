#pragma once
// RAII owner of one simavr MCU running one firmware image.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cosim/cycles.h"
#include "cosim/execution_core.h"
#include "cosim/fast_core.h"
#include "cosim/firmware_variables.h"

extern "C" {
#include <simavr/sim_avr.h>
#include <simavr/sim_irq.h>
}

namespace cosim {

struct AvrDeleter {
  void operator()(avr_t* avr) const noexcept;
};
using AvrPtr = std::unique_ptr<avr_t, AvrDeleter>;

// A message simavr logged while this MCU ran (warnings and errors only).
struct AvrLogLine {
  int level;  // simavr LOG_ERROR / LOG_WARNING ...
  std::string text;
};

struct AvrOptions {
  std::string mcu = "atmega2560";
  std::uint32_t f_cpu_hz = kMegaCpuHz;
  bool batch_instructions = true;  // RunUntil: up to the next cycle timer per avr_run (instruction_batch.h)
  ExecutionCore core = ExecutionCore::kFast;  // fast_core.h; kReference: simavr's interpreter
};

class Avr {
 public:
  // Loads an ELF or Intel HEX image (HEX: intel_hex.h, checked whole first).
  // Throws InputError with a one-line message naming the file when it is
  // missing, is neither an AVR ELF nor an Intel HEX file, is corrupt, does
  // not fit the flash or was built for another MCU.
  explicit Avr(const std::filesystem::path& firmware, const AvrOptions& options = {});
  ~Avr();
  Avr(const Avr&) = delete;
  Avr& operator=(const Avr&) = delete;

  avr_t* raw() const noexcept { return avr_.get(); }
  // A firmware variable as it is in SRAM now (firmware_variables.h).
  std::optional<double> Read(const FirmwareVariable& v) const noexcept {
    return ReadFirmwareVariable(v, avr_->data, std::uint32_t(avr_->ramend) + 1);
  }
  std::optional<std::int64_t> ReadInteger(const FirmwareVariable& v) const noexcept {
    return ReadFirmwareInteger(v, avr_->data, std::uint32_t(avr_->ramend) + 1);
  }
  Cycles cycle() const noexcept { return {avr_->cycle}; }
  std::uint32_t f_cpu_hz() const noexcept { return avr_->frequency; }
  const std::filesystem::path& firmware_path() const noexcept { return firmware_path_; }
  ExecutionCore core() const noexcept { return fast_core_ ? ExecutionCore::kFast : ExecutionCore::kReference; }

  // Runs instructions until the cycle counter reaches `until` (the first
  // instruction boundary at or after it) or the CPU stops (crash, done),
  // in batches up to the next cycle timer (instruction_batch.h).
  // Returns simavr's cpu state (cpu_Running, cpu_Sleeping, cpu_Done, cpu_Crashed, ...).
  int RunUntil(Cycles until);
  bool stopped() const noexcept;

  // IRQ of one port pin: port 'A'..'L', bit 0..7. Raising it drives the pin
  // from outside; subscribing to it sees the level the MCU outputs.
  avr_irq_t* PinIrq(char port, int bit) const;
  void DrivePin(char port, int bit, bool level) const;

  // EEPROM. The MCU starts erased (0xFF); the firmware file's EEPROM data
  // (an ELF's .eeprom, a HEX's records at 0x810000) is kept aside and loaded
  // only when asked (eeprom_image.h): an IDE upload never writes it.
  std::uint32_t eeprom_bytes() const noexcept { return std::uint32_t(avr_->e2end) + 1; }
  // The firmware's EEPROM data as a whole image (0xFF where it has none);
  // empty when the file has none.
  const std::vector<std::uint8_t>& firmware_eeprom() const noexcept { return firmware_eeprom_; }
  // Throws std::invalid_argument unless `image` is eeprom_bytes() long.
  void SetEeprom(const std::vector<std::uint8_t>& image);
  std::vector<std::uint8_t> Eeprom() const;

  // Warnings and errors simavr logged for this MCU so far.
  const std::vector<AvrLogLine>& log() const noexcept { return log_; }
  // Messages that mean the emulation is not faithful (unsupported mode,
  // timer pool full, ...); a run should fail on any.
  std::vector<std::string> FidelityErrors() const;

 private:
  static void LoggerThunk(avr_t* avr, int level, const char* format, va_list args) noexcept;
  static avr_cycle_count_t RunUntilTimer(avr_t*, avr_cycle_count_t, void*) noexcept;

  std::filesystem::path firmware_path_;
  AvrPtr avr_;
  std::vector<AvrLogLine> log_;
  std::vector<std::uint8_t> firmware_eeprom_;
  bool batch_instructions_ = true;
  std::unique_ptr<FastCore> fast_core_;  // before avr_ goes: it puts the interpreter back
};

}  // namespace cosim
