#include "python_tool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>

#include "install_paths.h"

extern char** environ;

namespace cosim::app {

std::filesystem::path FindToolScript(const char* env_var, const std::string& name) {
  if (const char* env = std::getenv(env_var); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  if (const auto data = InstalledDataDir(); !data.empty()) {
    const auto installed = data / name;
    if (std::filesystem::is_regular_file(installed, ec)) return installed;
  }
#ifdef COSIM_SOURCE_DIR
  const auto source = std::filesystem::path(COSIM_SOURCE_DIR) / "tools" / "plot" / name;
  if (std::filesystem::is_regular_file(source, ec)) return source;
#endif
  return {};
}

std::string FindMatplotlibPython() {
  std::vector<std::string> interpreters;
  if (const char* env = std::getenv("COSIM_PYTHON"); env != nullptr && *env != '\0') {
    interpreters.push_back(env);
  } else {
    interpreters = {"python3", "/usr/bin/python3"};
  }
  for (const std::string& python : interpreters) {
    if (RunChild({python, "-c", "import matplotlib"}, true) == 0) return python;
  }
  return {};
}

int RunChild(std::vector<std::string> args, bool quiet) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace cosim::app
