#pragma once
// One ATmega2560 at 16 MHz running one ELF, owned (RAII over simavr's avr_t
// and the firmware buffers), on simavr's C API alone: these probes build
// against stock and patched simavr alike, for the before/after benches that
// cannot use cosim::Avr (cosim::emulator links only the patched one).
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "simavr_probes/atmega2560.h"

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_elf.h>
}

namespace simavr_probes {

struct McuSetup {
  // Installed process-wide before the ELF is read, so that it sees every
  // message; nullptr keeps the one installed.
  avr_logger_p logger = nullptr;
  // avr->custom.data from before avr_init: a logger finds its owner by it.
  void* custom_data = nullptr;
  // avr->log from before the firmware loads; negative keeps simavr's default.
  int log_level = -1;
};

class ElfMcu {
 public:
  explicit ElfMcu(const std::filesystem::path& elf, const McuSetup& setup = {}) {
    if (setup.logger != nullptr) avr_global_logger_set(setup.logger);
    const std::string path = elf.string();
    if (elf_read_firmware(path.c_str(), &firmware_.image) != 0) throw std::runtime_error(path + ": unreadable ELF");
    std::unique_ptr<avr_t, FreeMemory> made(avr_make_mcu_by_name("atmega2560"));
    if (made == nullptr) throw std::runtime_error("simavr has no atmega2560");
    made->custom.data = setup.custom_data;
    if (avr_init(made.get()) != 0) throw std::runtime_error("simavr failed to initialise the atmega2560");
    avr_.reset(made.release());
    if (setup.log_level >= 0) avr_->log = std::uint8_t(setup.log_level & 0x0F);  // a 4-bit field
    firmware_.image.frequency = atmega2560::kFcpuHz;
    avr_load_firmware(avr_.get(), &firmware_.image);
    avr_->frequency = atmega2560::kFcpuHz;
  }

  avr_t* raw() const noexcept { return avr_.get(); }
  std::uint64_t cycle() const noexcept { return avr_->cycle; }

 private:
  struct FreeMemory {
    void operator()(avr_t* avr) const noexcept { std::free(avr); }
  };
  struct Terminate {
    void operator()(avr_t* avr) const noexcept {
      avr_terminate(avr);
      std::free(avr);
    }
  };
  struct Firmware {
    elf_firmware_t image{};
    Firmware() = default;
    Firmware(const Firmware&) = delete;
    Firmware& operator=(const Firmware&) = delete;
    ~Firmware() {
      std::free(image.flash);
      std::free(image.eeprom);
      std::free(image.fuse);
      std::free(image.lockbits);
    }
  };

  Firmware firmware_;  // declared first: the MCU goes before its image
  std::unique_ptr<avr_t, Terminate> avr_;
};

namespace detail {
inline void NoSleep(avr_t*, avr_cycle_count_t) noexcept {}
inline avr_cycle_count_t WakeUp(avr_t*, avr_cycle_count_t, void*) noexcept { return 0; }
}  // namespace detail

// Stock simavr paces sleep to the wall clock (its default sleep callback
// usleep()s until the host clock catches up) and sleeps the host on every
// UCSR0A poll (the UART's POLL_SLEEP flag); neither is emulation, both would
// distort timing and speed figures. (tests/fidelity/default_pacing_test.cpp
// checks that the patched simavr has neither by default.)
inline void DisableWallClockPacing(avr_t* avr) {
  avr->sleep = &detail::NoSleep;
  std::uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
}

// Runs to the first instruction boundary at or after `until`; false if the
// CPU stopped (crash, done, sleeping with interrupts off). A cycle timer due
// at `until` wakes a sleeping CPU there.
inline bool RunUntil(avr_t* avr, std::uint64_t until) {
  if (avr->cycle < until) avr_cycle_timer_register(avr, until - avr->cycle, &detail::WakeUp, avr);
  bool alive = true;
  while (avr->cycle < until) {
    const int state = avr_run(avr);
    if (state == cpu_Done || state == cpu_Crashed || state == cpu_Stopped) {
      alive = false;
      break;
    }
  }
  avr_cycle_timer_cancel(avr, &detail::WakeUp, avr);
  return alive;
}

}  // namespace simavr_probes
