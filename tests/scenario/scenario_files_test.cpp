// Every scenario file shipped in scenarios/ validates: the whole file loads,
// with ${COSIM_FIRMWARE_DIR} pointing at this build's firmware (whose ELFs
// must exist, as for a run). Files are found when the test binary starts,
// so a new file is one more test after the next build.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cosim/rig_file.h"
#include "cosim/scenario_loader.h"
#include "fixture_path.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> ScenarioFiles() {
  std::vector<fs::path> files;
  const fs::path root = fs::path(COSIM_SOURCE_DIR) / "scenarios";
  if (!fs::is_directory(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string TestName(const fs::path& file) {
  std::string name = fs::relative(file, fs::path(COSIM_SOURCE_DIR) / "scenarios").replace_extension().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class ScenarioFileTest : public ::testing::TestWithParam<fs::path> {};

TEST_P(ScenarioFileTest, Validates) {
  LoadOptions options;
  options.variables["COSIM_FIRMWARE_DIR"] = COSIM_FIRMWARE_BIN_DIR;
  try {
    if (IsRigFile(GetParam())) {  // scenarios/rigs/: the presets as rig files
      EXPECT_FALSE(LoadRigFile(GetParam()).name.empty());
      return;
    }
    const Scenario s = LoadScenario(GetParam(), options);
    EXPECT_FALSE(s.name.empty());
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioFileTest, ::testing::ValuesIn(ScenarioFiles()),
                         [](const ::testing::TestParamInfo<fs::path>& param_info) {
                           return TestName(param_info.param);
                         });

TEST(ScenarioFiles, ThePaperSetIsThere) {
  const auto files = ScenarioFiles();
  const auto count = std::count_if(files.begin(), files.end(),
                                   [](const fs::path& f) { return f.parent_path().filename() == "paper"; });
  EXPECT_GE(count, 7);
}

}  // namespace
}  // namespace cosim
