#include "cosim/avr.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "cosim/firmware_image.h"
#include "cosim/input_error.h"
#include "cosim/intel_hex.h"
#include "cosim/terminal_text.h"

extern "C" {
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_elf.h>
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

struct ElfFirmware {
  elf_firmware_t data{};
  ~ElfFirmware() {
    std::free(data.flash);
    std::free(data.eeprom);
    std::free(data.fuse);
    std::free(data.lockbits);
#if ELF_SYMBOLS
    for (std::uint32_t i = 0; i < data.symbolcount; ++i) std::free(data.symbol[i]);
    std::free(data.symbol);
#endif
  }
};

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

Avr::Avr(const std::filesystem::path& firmware, const AvrOptions& options) : firmware_path_(firmware) {
  static std::once_flag logger_installed;
  std::call_once(logger_installed, [] { avr_global_logger_set(&Avr::LoggerThunk); });

  const FirmwareFormat format = CheckFirmwareFile(firmware, options.mcu);

  avr_.reset(avr_make_mcu_by_name(options.mcu.c_str()));
  if (!avr_) throw InputError(firmware.string() + ": simavr has no MCU named '" + options.mcu + "'");
  avr_->custom.data = this;
  if (avr_init(avr_.get()) != 0) throw std::runtime_error(firmware.string() + ": simavr failed to initialise " + options.mcu);
  avr_->frequency = options.f_cpu_hz;
  avr_->sleep = &NoSleep;

  if (format == FirmwareFormat::kElf) {
    ElfFirmware elf;
    if (elf_read_firmware(firmware.c_str(), &elf.data) != 0) {
      throw InputError(firmware.string() + ": unreadable ELF (no loadable AVR sections)");
    }
    if (elf.data.mmcu[0] != '\0' && options.mcu != elf.data.mmcu) {
      throw InputError(firmware.string() + ": ELF .mmcu section names " + elf.data.mmcu + ", not " + options.mcu);
    }
    if (elf.data.flashsize == 0) throw InputError(firmware.string() + ": ELF has no code");
    if (elf.data.flashsize > avr_->flashend + 1u) {
      throw InputError(firmware.string() + ": code of " + std::to_string(elf.data.flashsize) +
                       " bytes does not fit the " + std::to_string(avr_->flashend + 1u) + " bytes of flash");
    }
    elf.data.frequency = options.f_cpu_hz;  // Arduino builds carry no .mmcu section: ours wins
    avr_load_firmware(avr_.get(), &elf.data);
  } else {
    // Our reader, not simavr's: it checks the whole file before a byte is loaded.
    const HexImage hex = ReadIntelHex(firmware, avr_->flashend + 1u, options.mcu);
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
  stop_requested_ = false;
  avr_t* avr = avr_.get();
  if (avr->cycle < until.count) {
    avr_cycle_timer_register(avr, until.count - avr->cycle, &Avr::RunUntilTimer, this);
  }
  int state = avr->state;
  while (avr->cycle < until.count && !stop_requested_) {
    state = avr_run(avr);
    if (state == cpu_Done || state == cpu_Crashed || state == cpu_Stopped) break;
  }
  avr_cycle_timer_cancel(avr, &Avr::RunUntilTimer, this);
  return state;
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
