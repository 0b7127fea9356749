#include "cosim/build_version.h"

namespace cosim {

std::string VersionLine(const BuildVersion& v) {
  return "cosim " + std::string(v.project) + " (git " + std::string(v.git_commit) + "), simavr " +
         std::string(v.simavr) + " with " + std::string(v.simavr_patches);
}

}  // namespace cosim
