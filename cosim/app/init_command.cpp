// `cosim init DIR`: writes the starter files (starter_files.h) into a firmware
// repository. Nothing is overwritten: if any of them exists, none is written
// and the command exits 2 naming it.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "command.h"
#include "cosim/input_error.h"
#include "starter_files.h"

namespace cosim::app {
namespace {

int Init(const std::filesystem::path& dir) {
  const auto files = StarterFiles();
  try {
    for (const StarterFile& f : files) {
      const auto path = dir / f.relative_path;
      std::error_code ec;
      if (std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
        throw InputError(path.string() + ": expected no file here (cosim init never overwrites), got one");
      }
    }
    for (const StarterFile& f : files) {
      const auto path = dir / f.relative_path;
      std::filesystem::create_directories(path.parent_path());
      std::ofstream out(path, std::ios::binary);
      out << f.text;
      out.close();
      if (!out) throw InputError(path.string() + ": write failed");
      if (f.executable) {
        std::filesystem::permissions(path,
                                     std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec |
                                         std::filesystem::perms::others_exec,
                                     std::filesystem::perm_options::add);
      }
      std::printf("wrote           %s\n", path.string().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return ExitCodeOf(e);
  }
  return kExitOk;
}

}  // namespace

void AddInitCommand(CLI::App& app, CommandResult& result) {
  auto dir = std::make_shared<std::string>();
  CLI::App* init = app.add_subcommand(
      "init", "write a starter scenario, a rig file placeholder and a CI snippet into a firmware repository");
  init->add_option("dir", *dir, "the repository's directory (files go under DIR/cosim/)")
      ->required()
      ->check(Utf8Path());
  init->callback([dir, &result] { result.exit_code = Init(*dir); });
}

}  // namespace cosim::app
