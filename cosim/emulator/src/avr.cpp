#include "cosim/avr.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "cosim/elf_image.h"
#include "cosim/firmware_image.h"
#include "cosim/input_error.h"
#include "cosim/instruction_batch.h"
#include "cosim/intel_hex.h"
#include "cosim/terminal_text.h"

extern "C" {
#include <simavr/avr_eeprom.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

void AvrDeleter::operator()(avr_t* avr) const noexcept {
  avr_terminate(avr);
  std::free(avr);
}

namespace {

// The wall-clock pacing of simavr's default sleep would make a sleeping
// sketch run at 1x real time; the engine owns pacing, so sleeping is free.
void NoSleep(avr_t*, avr_cycle_count_t) {}

}  // namespace

void Avr::LoggerThunk(avr_t* avr, int level, const char* format, va_list args) noexcept {
  if (level > LOG_WARNING) return;  // trace/debug chatter is not kept
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, format, args);
  std::string text = StripTerminalEscapes(buffer);  // also drops the trailing newline
  Avr* self = avr ? static_cast<Avr*>(avr->custom.data) : nullptr;
  if (self == nullptr) {
    std::fprintf(stderr, "simavr: %s\n", text.c_str());
    return;
  }
  try {
    self->log_.push_back({level, std::move(text)});
  } catch (...) {
    // Out of memory while logging: dropping the line is all we can do.
  }
}

Avr::Avr(const std::filesystem::path& firmware, const AvrOptions& options)
    : firmware_path_(firmware), batch_instructions_(options.batch_instructions) {
  static std::once_flag logger_installed;
  std::call_once(logger_installed, [] { avr_global_logger_set(&Avr::LoggerThunk); });

  const FirmwareFormat format = CheckFirmwareFile(firmware, options.mcu);

  avr_.reset(avr_make_mcu_by_name(options.mcu.c_str()));
  if (!avr_) throw InputError(firmware.string() + ": simavr has no MCU named '" + options.mcu + "'");
  avr_->custom.data = this;
  if (avr_init(avr_.get()) != 0)
    throw std::runtime_error(firmware.string() + ": simavr failed to initialise " + options.mcu);
  avr_->frequency = options.f_cpu_hz;
  avr_->sleep = &NoSleep;

  if (format == FirmwareFormat::kElf) {
    // Our reader, not simavr's: it checks the file before a byte is loaded,
    // and a .mmcu section names the MCU but configures nothing.
    ElfImage elf = ReadElfImage(firmware, {avr_->flashend + 1u, avr_->e2end + 1u, std::uint32_t(sizeof avr_->fuse)});
    if (!elf.mmcu.empty() && options.mcu != elf.mmcu) {
      throw InputError(firmware.string() + ": ELF .mmcu section names " + elf.mmcu + ", not " + options.mcu);
    }
    avr_loadcode(avr_.get(), elf.flash.data(), std::uint32_t(elf.flash.size()), elf.flash_base);
    avr_->codeend = elf.code_end_byte;
    if (!elf.eeprom.empty()) {
      firmware_eeprom_.assign(eeprom_bytes(), 0xFF);
      std::copy(elf.eeprom.begin(), elf.eeprom.end(), firmware_eeprom_.begin());
    }
    std::copy(elf.fuses.begin(), elf.fuses.end(), avr_->fuse);
    if (elf.lockbits) avr_->lockbits = *elf.lockbits;
  } else {
    // Our reader, not simavr's: it checks the whole file before a byte is loaded.
    const HexImage hex = ReadIntelHex(firmware, avr_->flashend + 1u, options.mcu, eeprom_bytes());
    if (!hex.eeprom.empty()) firmware_eeprom_.assign(eeprom_bytes(), 0xFF);
    for (const HexSegment& segment : hex.eeprom) {
      std::copy(segment.bytes.begin(), segment.bytes.end(), firmware_eeprom_.begin() + segment.address);
    }
    for (const HexSegment& segment : hex.segments) {
      avr_loadcode(avr_.get(), const_cast<std::uint8_t*>(segment.bytes.data()), std::uint32_t(segment.bytes.size()),
                   segment.address);
    }
    avr_->codeend = hex.end();  // like an ELF's end of code: a jump past the image is a crash
  }
  avr_->frequency = options.f_cpu_hz;

  // The UART's console echo and its poll-sleep (which sleeps the host while
  // the firmware polls for input) would both distort a run.
  std::uint32_t flags = 0;
  avr_ioctl(avr_.get(), AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~std::uint32_t(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(avr_.get(), AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  for (char uart : {'1', '2', '3'}) {
    std::uint32_t f = 0;
    if (avr_ioctl(avr_.get(), AVR_IOCTL_UART_GET_FLAGS(uart), &f) == 0) {
      f &= ~std::uint32_t(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
      avr_ioctl(avr_.get(), AVR_IOCTL_UART_SET_FLAGS(uart), &f);
    }
  }
  if (options.core == ExecutionCore::kFast) fast_core_ = std::make_unique<FastCore>(avr_.get());
}

Avr::~Avr() {
  if (avr_) avr_cycle_timer_cancel(avr_.get(), &Avr::RunUntilTimer, this);
}

avr_cycle_count_t Avr::RunUntilTimer(avr_t*, avr_cycle_count_t, void*) noexcept {
  return 0;  // exists only so a sleeping CPU wakes at the requested cycle
}

bool Avr::stopped() const noexcept {
  const int s = avr_->state;
  return s == cpu_Done || s == cpu_Crashed || s == cpu_Stopped;
}

int Avr::RunUntil(Cycles until) {
  avr_t* avr = avr_.get();
  if (avr->cycle < until.count) {
    avr_cycle_timer_register(avr, until.count - avr->cycle, &Avr::RunUntilTimer, this);
  }
  int state = avr->state;
  while (avr->cycle < until.count) {
    state = RunBatch(avr, batch_instructions_ ? until.count - avr->cycle : 1);
    if (state == cpu_Done || state == cpu_Crashed || state == cpu_Stopped) break;
  }
  avr_cycle_timer_cancel(avr, &Avr::RunUntilTimer, this);
  return state;
}

void Avr::SetEeprom(const std::vector<std::uint8_t>& image) {
  if (image.size() != eeprom_bytes()) {
    throw std::invalid_argument("an EEPROM image of " + std::to_string(image.size()) + " bytes for the " +
                                std::to_string(eeprom_bytes()) + " bytes of the MCU");
  }
  std::vector<std::uint8_t> copy = image;  // simavr copies from a non-const pointer
  avr_eeprom_desc_t desc{copy.data(), 0, std::uint32_t(copy.size())};
  avr_ioctl(avr_.get(), AVR_IOCTL_EEPROM_SET, &desc);
}

std::vector<std::uint8_t> Avr::Eeprom() const {
  std::vector<std::uint8_t> image(eeprom_bytes());
  avr_eeprom_desc_t desc{image.data(), 0, std::uint32_t(image.size())};
  avr_ioctl(avr_.get(), AVR_IOCTL_EEPROM_GET, &desc);
  return image;
}

avr_irq_t* Avr::PinIrq(char port, int bit) const {
  if (port < 'A' || port > 'L' || port == 'I' || bit < 0 || bit > 7) {
    throw std::invalid_argument(std::string("no such pin P") + port + std::to_string(bit));
  }
  avr_irq_t* irq = avr_io_getirq(avr_.get(), AVR_IOCTL_IOPORT_GETIRQ(port), bit);
  if (irq == nullptr) throw std::invalid_argument(std::string("MCU has no port ") + port);
  return irq;
}

void Avr::DrivePin(char port, int bit, bool level) const { avr_raise_irq(PinIrq(port, bit), level ? 1 : 0); }

std::vector<std::string> Avr::FidelityErrors() const {
  std::vector<std::string> errors;
  for (const auto& line : log_) {
    if (line.level <= LOG_ERROR || line.text.find("UNSUPPORTED") != std::string::npos ||
        line.text.find("unsupported") != std::string::npos || line.text.find("pool") != std::string::npos) {
      errors.push_back(line.text);
    }
  }
  return errors;
}

}  // namespace cosim
