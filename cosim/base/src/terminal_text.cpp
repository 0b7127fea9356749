#include "cosim/terminal_text.h"

namespace cosim {

std::string StripTerminalEscapes(std::string_view text) {
  constexpr char kEsc = '\x1b';
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == kEsc) {
      if (i + 1 < text.size() && text[i + 1] == '[') {
        // CSI: parameter and intermediate bytes 0x20-0x3F, then one final byte 0x40-0x7E.
        i += 2;
        while (i < text.size() && static_cast<unsigned char>(text[i]) >= 0x20 &&
               static_cast<unsigned char>(text[i]) <= 0x3F) {
          ++i;
        }
        // i is now on the final byte (skipped by the loop's ++i) or past the end
      } else if (i + 1 < text.size()) {
        ++i;  // a two-byte escape
      }
      continue;
    }
    if ((c < 0x20 && c != '\t') || c == 0x7F) continue;
    out.push_back(static_cast<char>(c));
  }
  return out;
}

}  // namespace cosim
