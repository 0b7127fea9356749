#pragma once
// Scenario file (YAML) -> validated cosim::Scenario. The whole file is
// checked before anything runs; the first problem found is thrown as a
// ScenarioError whose one-line message is
//   <file>:<line>:<column>: expected <what>, got <what>
// (unknown keys, wrong types, missing fields, impossible values, bad units,
// a firmware file that is missing relative to the YAML or corrupt, text that
// is not UTF-8, a file larger than kMaxScenarioBytes). The format is
// documented in README.md ("How to write a scenario"), with full examples in
// scenarios/examples/.
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "cosim/input_error.h"
#include "cosim/scenario.h"

namespace cosim {

// A scenario file is a page or two of YAML; the cap keeps a runaway or
// generated file from costing gigabytes (yaml-cpp holds ~60x the text) before
// it is refused.
inline constexpr std::uintmax_t kMaxScenarioBytes = 1 << 20;

class ScenarioError : public InputError {
 public:
  ScenarioError(const std::string& file, int line, int column, const std::string& what_was_wrong);
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }                     // 1-based
  int column() const noexcept { return column_; }                 // 1-based
  const std::string& detail() const noexcept { return detail_; }  // without the location

 private:
  std::string file_;
  int line_;
  int column_;
  std::string detail_;
};

struct LoadOptions {
  // ${NAME} in the firmware path expands to variables[NAME], else to the
  // environment variable NAME; undefined is an error. `cosim run` defines
  // COSIM_FIRMWARE_DIR (the built firmware/ directory).
  std::map<std::string, std::string> variables;
  // Off only for tools that validate structure without a build (never for runs).
  bool check_firmware_file = true;
  // Replaces the scenario's `firmware:` (`cosim run --firmware`), relative to
  // the current directory and checked as the scenario's would be.
  std::filesystem::path firmware_override;
};

Scenario LoadScenario(const std::filesystem::path& file, const LoadOptions& options = {});

// The same from text; `file` names it in messages and anchors relative paths.
Scenario LoadScenarioFromString(const std::string& yaml_text, const std::filesystem::path& file,
                                const LoadOptions& options = {});

}  // namespace cosim
