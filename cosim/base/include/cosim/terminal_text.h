#pragma once
// simavr colours some of its messages for a terminal (ESC [ 31 m ... ESC [ 0 m);
// a message we keep goes into outcomes, JSON and JUnit, where those bytes
// are noise (and, in XML, invalid).
#include <string>
#include <string_view>

namespace cosim {

// The text without terminal escape sequences (CSI "ESC [ ... final", two-byte
// "ESC x") and without other C0 control characters except tab.
std::string StripTerminalEscapes(std::string_view text);

}  // namespace cosim
