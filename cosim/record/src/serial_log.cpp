#include "cosim/serial_log.h"

#include <cinttypes>
#include <cstdio>

namespace cosim {

SerialLogWriter::SerialLogWriter(const std::filesystem::path& path, std::uint32_t f_cpu_hz)
    : file_(path), f_cpu_hz_(f_cpu_hz) {
  std::fputs("# cycle time_s dir text (fw>: sent by the firmware, >fw: sent to it)\n", file_.get());
}

// As SplitLines: a line ends at '\n', a '\r' before it is dropped.
void SerialLogWriter::Feed(Direction& d, const SerialByte& byte) {
  if (!d.is_open) {
    d.open.cycle = byte.cycle;
    d.open.text.clear();
    d.is_open = true;
  }
  if (byte.value != '\n') {
    d.open.text.push_back(char(byte.value));
    return;
  }
  if (!d.open.text.empty() && d.open.text.back() == '\r') d.open.text.pop_back();
  d.lines.push_back(std::move(d.open));
  d.open = SerialLine{};
  d.is_open = false;
}

void SerialLogWriter::Write(const SerialLine& line, bool to_firmware) {
  std::fprintf(file_.get(), "%" PRIu64 " %.9f %s %s\n", line.cycle.count, ToSeconds(line.cycle, f_cpu_hz_),
               to_firmware ? ">fw" : "fw>", line.text.c_str());
}

void SerialLogWriter::Flush(Cycles now) {
  // Input first on a tie: a byte sent at a cycle can be answered at it. A
  // direction's next line starts no earlier than its open line, or than `now`.
  for (;;) {
    const bool have_in = !in_.lines.empty(), have_out = !out_.lines.empty();
    if (!have_in && !have_out) return;
    if (have_in && have_out) {
      const bool take_in = in_.lines.front().cycle <= out_.lines.front().cycle;
      Direction& d = take_in ? in_ : out_;
      Write(d.lines.front(), take_in);
      d.lines.pop_front();
      continue;
    }
    const bool take_in = have_in;
    Direction& d = take_in ? in_ : out_;
    const Direction& other = take_in ? out_ : in_;
    const Cycles other_next = other.is_open ? other.open.cycle : now;
    const Cycles c = d.lines.front().cycle;
    if (take_in ? c > other_next : c >= other_next) return;
    Write(d.lines.front(), take_in);
    d.lines.pop_front();
  }
}

void SerialLogWriter::Commit() {
  for (Direction* d : {&out_, &in_}) {
    if (d->is_open) d->lines.push_back(std::move(d->open));
    d->is_open = false;
  }
  Flush(Cycles{~std::uint64_t{0}});
  file_.Commit();
}

void WriteSerialLog(const std::filesystem::path& path, const std::vector<SerialByte>& from_firmware,
                    const std::vector<SerialByte>& to_firmware, std::uint32_t f_cpu_hz) {
  SerialLogWriter log(path, f_cpu_hz);
  for (const SerialByte& b : from_firmware) log.FromFirmware(b);
  for (const SerialByte& b : to_firmware) log.ToFirmware(b);
  log.Commit();
}

}  // namespace cosim
