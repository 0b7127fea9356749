#pragma once
// Scenario text for loader tests about other sections than the wiring: a
// firmware scenario naming no wiring gets `wiring: default` appended (after
// the text, so the lines its messages name stay). wiring_test.cpp tests the
// wiring itself.
#include <string>

namespace cosim::test {

inline std::string WithDefaultWiring(std::string text) {
  const bool firmware =
      text.find("firmware:") != std::string::npos && text.find("controller: model") == std::string::npos;
  // A rig file (`rig:` at the top) is not a scenario.
  const bool rig_file = text.rfind("rig:", 0) == 0 || text.find("\nrig:") != std::string::npos;
  if (!firmware || rig_file || text.find("wiring:") != std::string::npos) return text;
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text + "wiring: default\n";
}

}  // namespace cosim::test
