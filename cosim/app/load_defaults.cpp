#include "load_defaults.h"

#include <cstdlib>
#include <filesystem>

#include "install_paths.h"

namespace cosim::app {

LoadOptions DefaultLoadOptions() {
  LoadOptions load;
  if (std::getenv("COSIM_FIRMWARE_DIR") != nullptr) return load;
  const std::filesystem::path data = InstalledDataDir();
  if (!data.empty()) {
    load.variables["COSIM_FIRMWARE_DIR"] = (data / "firmware").string();
    return load;
  }
#ifdef COSIM_FIRMWARE_DIR
  load.variables["COSIM_FIRMWARE_DIR"] = COSIM_FIRMWARE_DIR;
#endif
  return load;
}

}  // namespace cosim::app
