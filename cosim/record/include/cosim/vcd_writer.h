#pragma once
// Value change dump of the wired pins, for GTKWave. Time unit: the CPU
// cycle expressed exactly in picoseconds (62500 ps at 16 MHz). Change() is
// called from simavr pin hooks: it formats into a fixed buffer and writes
// with stdio when the buffer fills; nothing allocates after Begin().
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/atomic_file.h"
#include "cosim/cycles.h"

namespace cosim {

class VcdWriter {
 public:
  VcdWriter(const std::filesystem::path& path, std::uint32_t f_cpu_hz);
  VcdWriter(const VcdWriter&) = delete;
  VcdWriter& operator=(const VcdWriter&) = delete;

  // Before Begin(): declares a signal; returns its id for Change().
  int AddWire(const std::string& name, int width_bits = 1);
  // Writes the header and every signal's initial value at `start`.
  void Begin(Cycles start, const std::vector<std::uint32_t>& initial_values);
  void Change(Cycles when, int id, std::uint32_t value) noexcept;
  void Commit(Cycles end);

 private:
  struct Wire {
    std::string name;
    int width;
    std::string code;
  };
  void FlushBuffer() noexcept;
  void WriteValue(int id, std::uint32_t value) noexcept;
  void Put(const char* text, std::size_t size) noexcept;
  void PutTime(Cycles when) noexcept;

  AtomicFile file_;
  std::uint64_t time_units_per_cycle_ = 1;
  std::string timescale_;
  std::vector<Wire> wires_;
  std::vector<std::uint32_t> values_;
  bool begun_ = false;
  bool have_time_ = false;
  Cycles last_time_{0};
  char buffer_[1 << 16];
  std::size_t used_ = 0;
};

}  // namespace cosim
