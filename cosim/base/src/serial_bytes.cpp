#include "cosim/serial_bytes.h"

namespace cosim {

std::string SerialText(const std::vector<SerialByte>& bytes) {
  std::string text;
  text.reserve(bytes.size());
  for (const SerialByte& b : bytes) text.push_back(char(b.value));
  return text;
}

std::vector<SerialLine> SplitLines(const std::vector<SerialByte>& bytes, bool include_partial) {
  std::vector<SerialLine> lines;
  SerialLine current;
  bool open = false;
  for (const SerialByte& b : bytes) {
    if (!open) {
      current.cycle = b.cycle;
      current.text.clear();
      open = true;
    }
    if (b.value == '\n') {
      if (!current.text.empty() && current.text.back() == '\r') current.text.pop_back();
      lines.push_back(current);
      open = false;
    } else {
      current.text.push_back(char(b.value));
    }
  }
  if (open && include_partial) lines.push_back(current);
  return lines;
}

}  // namespace cosim
