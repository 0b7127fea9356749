#include "cosim/report_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "cosim/utf8.h"

namespace cosim {

std::string XmlEscape(const std::string& raw) {
  const std::string s = ReplaceInvalidUtf8(raw);  // names are checked; firmware output may be anything
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 forbids most control characters even escaped.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string JsonQuoted(std::string_view s, HighBytes high) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || (high == HighBytes::kAsCodePoints && c >= 0x7f)) {
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 15];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

std::string JsonString(const std::string& raw) { return JsonQuoted(ReplaceInvalidUtf8(raw), HighBytes::kAsIs); }

std::string FormatDouble(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string JsonNumber(double v, const char* format) { return std::isfinite(v) ? FormatDouble(v, format) : "null"; }

std::string ShortestDouble(double v) {
  char buffer[32];  // a double needs at most 24
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string VerdictNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "never" : "-inf";
  return FormatDouble(v, "%.4g");
}

}  // namespace cosim
