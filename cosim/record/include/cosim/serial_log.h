#pragma once
// The serial log of a run: every line the firmware sent and every line sent
// to it, in cycle order, each stamped with the cycle of its first byte:
//
//   # cycle time_s dir text      (dir "fw>": from the firmware, ">fw": to it)
//   12000345 0.750021562 fw> T,750,12,...
//
// Written as the run goes (plain data: no simavr): a line goes to the file
// once no line of the other direction can still come before it, so only the
// lines not yet placed are in memory, not the run's bytes.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <vector>

#include "cosim/atomic_file.h"
#include "cosim/serial_bytes.h"

namespace cosim {

class SerialLogWriter {
 public:
  SerialLogWriter(const std::filesystem::path& path, std::uint32_t f_cpu_hz);
  // Bytes of each direction in cycle order.
  void FromFirmware(const SerialByte& byte) { Feed(out_, byte); }
  void ToFirmware(const SerialByte& byte) { Feed(in_, byte); }
  // Writes every complete line that no byte at or after `now` can precede.
  void Flush(Cycles now);
  // Writes the rest (unterminated last lines too) and renames the file into place.
  void Commit();

 private:
  struct Direction {
    std::deque<SerialLine> lines;  // complete, not yet written
    SerialLine open;
    bool is_open = false;
  };
  static void Feed(Direction& d, const SerialByte& byte);
  void Write(const SerialLine& line, bool to_firmware);

  AtomicFile file_;
  std::uint32_t f_cpu_hz_;
  Direction out_, in_;
};

// The whole log at once (the same file as SerialLogWriter gives).
void WriteSerialLog(const std::filesystem::path& path, const std::vector<SerialByte>& from_firmware,
                    const std::vector<SerialByte>& to_firmware, std::uint32_t f_cpu_hz);

}  // namespace cosim
