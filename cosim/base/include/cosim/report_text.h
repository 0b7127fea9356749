#pragma once
// Text escaping for the JSON and JUnit reports (run_report.cpp, cosim/compare):
// one implementation, so every report treats firmware output the same way.
#include <string>
#include <string_view>

namespace cosim {

// XML attribute/text: the five entities; control characters XML 1.0 forbids become '?'.
std::string XmlEscape(const std::string& raw);
// How JsonQuoted writes bytes from 0x7f up: as they are (UTF-8 text), or
// each as the code point of its value (raw bytes, e.g. a serial console's).
enum class HighBytes { kAsIs, kAsCodePoints };
// `s` as a quoted JSON string: quote, backslash and control characters escaped.
std::string JsonQuoted(std::string_view s, HighBytes high);
// A quoted JSON string; invalid UTF-8 is replaced first (firmware output may be anything).
std::string JsonString(const std::string& raw);
// `v` through one printf double conversion (`format`, e.g. "%.6g").
std::string FormatDouble(double v, const char* format);
// FormatDouble (%.10g unless told), or null for a value that is not finite
// (JSON has no infinity: "never").
std::string JsonNumber(double v, const char* format = "%.10g");
// The shortest text that reads back as exactly `v` (std::to_chars): "0.1", "1e+06", "inf", "nan".
std::string ShortestDouble(double v);
// %.4g for a person reading a verdict; +inf is "never" (a time that never came), -inf "-inf".
std::string VerdictNumber(double v);

}  // namespace cosim
