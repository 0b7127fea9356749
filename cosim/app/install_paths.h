#pragma once
// Where an installed cosim finds what it ships beside it (cmake --install):
//   <prefix>/bin/cosim
//   <prefix>/share/pendulum-cosim/plot_run.py, animate_run.py
//   <prefix>/share/pendulum-cosim/rigs/{table1,rig,fig12_heavy}.yaml (the presets as rig files)
//   <prefix>/share/pendulum-cosim/firmware/pendulum/pendulum_firmware.elf (optional)
//   <prefix>/share/pendulum-cosim/scenarios/examples/*.yaml
//   <prefix>/lib/cmake/PendulumCosim/ (find_package(PendulumCosim): cmake/package/)
// Run from the build tree, these are absent and the build's own paths apply.
#include <filesystem>

namespace cosim::app {

// <prefix>/share/pendulum-cosim of the running executable, or empty if that
// directory does not exist (a build-tree cosim).
std::filesystem::path InstalledDataDir();

}  // namespace cosim::app
