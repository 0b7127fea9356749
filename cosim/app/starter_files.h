#pragma once
// What `cosim init DIR` writes into a firmware repository: the texts and
// where they go (relative to DIR).
#include <string>
#include <vector>

namespace cosim::app {

struct StarterFile {
  std::string relative_path;
  std::string text;
  bool executable = false;
};

// A starter scenario (the paper firmware's release, every rig signal wired
// explicitly), a rig file placeholder, a CMake fragment for
// find_package(PendulumCosim) + cosim_add_scenario_tests, and a CI shell script.
std::vector<StarterFile> StarterFiles();

}  // namespace cosim::app
