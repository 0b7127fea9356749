#pragma once
// How every subcommand that reads scenarios loads them: ${COSIM_FIRMWARE_DIR}
// is the environment's, else an installed cosim's share/pendulum-cosim/firmware,
// else this build's firmware/ directory.
#include "cosim/scenario_loader.h"

namespace cosim::app {

LoadOptions DefaultLoadOptions();

}  // namespace cosim::app
