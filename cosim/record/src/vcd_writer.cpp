#include "cosim/vcd_writer.h"

#include <charconv>
#include <cstring>
#include <stdexcept>

namespace cosim {

VcdWriter::VcdWriter(const std::filesystem::path& path, std::uint32_t f_cpu_hz) : file_(path) {
  // The coarsest unit that makes one cycle an integer number of units.
  struct Unit {
    const char* name;
    std::uint64_t per_second;
  };
  for (Unit unit :
       {Unit{"1 ns", 1'000'000'000ull}, Unit{"1 ps", 1'000'000'000'000ull}, Unit{"1 fs", 1'000'000'000'000'000ull}}) {
    if (unit.per_second % f_cpu_hz == 0) {
      time_units_per_cycle_ = unit.per_second / f_cpu_hz;
      timescale_ = unit.name;
      return;
    }
  }
  throw std::invalid_argument("VCD: no integer time unit for a " + std::to_string(f_cpu_hz) + " Hz clock");
}

int VcdWriter::AddWire(const std::string& name, int width_bits) {
  if (begun_) throw std::logic_error("VCD: AddWire after Begin");
  const int id = int(wires_.size());
  // Identifier codes: printable ASCII from '!' , base 94.
  std::string code;
  int n = id;
  do {
    code.push_back(char('!' + n % 94));
    n /= 94;
  } while (n > 0);
  wires_.push_back({name, width_bits, code});
  return id;
}

void VcdWriter::Begin(Cycles start, const std::vector<std::uint32_t>& initial_values) {
  std::string header = "$date pendulum-cosim $end\n$version pendulum-cosim lockstep engine $end\n$timescale " +
                       timescale_ + " $end\n$scope module board $end\n";
  for (const Wire& w : wires_) {
    header += "$var wire " + std::to_string(w.width) + " " + w.code + " " + w.name;
    if (w.width > 1) header += " [" + std::to_string(w.width - 1) + ":0]";
    header += " $end\n";
  }
  header += "$upscope $end\n$enddefinitions $end\n";
  Put(header.data(), header.size());
  values_.assign(wires_.size(), 0);
  PutTime(start);
  Put("$dumpvars\n", 10);
  for (std::size_t i = 0; i < wires_.size(); ++i) {
    values_[i] = i < initial_values.size() ? initial_values[i] : 0;
    WriteValue(int(i), values_[i]);
  }
  Put("$end\n", 5);
  begun_ = true;
}

void VcdWriter::Put(const char* text, std::size_t size) noexcept {
  if (used_ + size > sizeof buffer_) FlushBuffer();
  if (size > sizeof buffer_) {
    file_.Write(text, size);
    return;
  }
  std::memcpy(buffer_ + used_, text, size);
  used_ += size;
}

void VcdWriter::FlushBuffer() noexcept {
  file_.Write(buffer_, used_);
  used_ = 0;
}

void VcdWriter::PutTime(Cycles when) noexcept {
  char text[32];
  text[0] = '#';
  char* end = std::to_chars(text + 1, text + sizeof text - 1, when.count * time_units_per_cycle_).ptr;
  *end++ = '\n';
  Put(text, std::size_t(end - text));
  last_time_ = when;
  have_time_ = true;
}

void VcdWriter::WriteValue(int id, std::uint32_t value) noexcept {
  const Wire& w = wires_[std::size_t(id)];
  char text[48];
  std::size_t n = 0;
  if (w.width == 1) {
    text[n++] = value ? '1' : '0';
  } else {
    text[n++] = 'b';
    bool leading = true;
    for (int bit = w.width - 1; bit >= 0; --bit) {
      const bool one = (value >> bit) & 1u;
      if (one) leading = false;
      if (!leading || bit == 0) text[n++] = one ? '1' : '0';
    }
    text[n++] = ' ';
  }
  std::memcpy(text + n, w.code.data(), w.code.size());
  n += w.code.size();
  text[n++] = '\n';
  Put(text, n);
}

void VcdWriter::Change(Cycles when, int id, std::uint32_t value) noexcept {
  if (!begun_ || id < 0 || std::size_t(id) >= values_.size()) return;
  if (values_[std::size_t(id)] == value && wires_[std::size_t(id)].width == 1) return;
  values_[std::size_t(id)] = value;
  if (when < last_time_) when = last_time_;  // VCD times never go back
  if (!have_time_ || when != last_time_) PutTime(when);
  WriteValue(id, value);
}

void VcdWriter::Commit(Cycles end) {
  if (!have_time_ || end > last_time_) PutTime(end);
  FlushBuffer();
  file_.Commit();
}

}  // namespace cosim
