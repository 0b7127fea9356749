#pragma once
// Which cosim made a report: `cosim --version`, the JSON summary's
// "cosim_version" and the JUnit <properties> all say this (values fixed at
// configure time by cmake/CosimVersion.cmake).
#include <string>
#include <string_view>

namespace cosim {

struct BuildVersion {
  std::string_view project;         // CMake's project(VERSION), e.g. "0.1.0"
  std::string_view git_commit;      // 12 hex digits, or "unknown" outside a checkout
  std::string_view simavr;          // the Debian source package, e.g. "1.6+dfsg-3"
  std::string_view simavr_patches;  // "18 patches sha256:0123456789ab"
};

const BuildVersion& CosimBuildVersion();

// "cosim 0.1.0 (git 0123456789ab), simavr 1.6+dfsg-3 with 18 patches sha256:0123456789ab"
std::string VersionLine(const BuildVersion& version = CosimBuildVersion());

}  // namespace cosim
