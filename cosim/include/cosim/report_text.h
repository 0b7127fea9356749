#pragma once
// Text escaping for the JSON and JUnit reports (run_report.cpp, cosim/compare):
// one implementation, so every report treats firmware output the same way.
#include <string>

namespace cosim {

// XML attribute/text: the five entities; control characters XML 1.0 forbids become '?'.
std::string XmlEscape(const std::string& raw);
// A quoted JSON string; invalid UTF-8 is replaced first (firmware output may be anything).
std::string JsonString(const std::string& raw);
// %.10g, or null for a value that is not finite (JSON has no infinity: "never").
std::string JsonNumber(double v);

}  // namespace cosim
