#pragma once
// A loader test's fixture: a fresh directory per test holding fw/hello.elf
// and fw/hello.hex, scenario text written there as s.yaml, and the loader's
// message with the directory cut off ("s.yaml:3:9: expected ...").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cosim/scenario_loader.h"
#include "fixture_path.h"
#include "fresh_dir_test.h"
#include "scenario_text.h"

namespace cosim::test {

class ScenarioDirTest : public FreshDirTest {
 protected:
  void SetUp() override {
    FreshDirTest::SetUp();
    std::filesystem::create_directories(dir_ / "fw");
    std::filesystem::copy_file(FixtureElf("hello"), dir_ / "fw" / "hello.elf");
    std::filesystem::copy_file(FixtureHex("hello"), dir_ / "fw" / "hello.hex");
  }

  // s.yaml (WithDefaultWiring: the tests here are about other sections).
  std::filesystem::path Write(const std::string& text) {
    const std::filesystem::path file = dir_ / "s.yaml";
    std::ofstream(file) << WithDefaultWiring(text);
    return file;
  }
  Scenario Load(const std::string& text) { return LoadScenario(Write(text)); }
  std::string ErrorOf(const std::string& text) { return LoadError(Write(text)); }
  // The whole message, the file's path replaced by its name; "no error" if it loads.
  static std::string LoadError(const std::filesystem::path& file) {
    try {
      LoadScenario(file);
    } catch (const ScenarioError& e) {
      std::string m = e.what();
      const std::string prefix = file.string();
      if (m.rfind(prefix, 0) == 0) m = file.filename().string() + m.substr(prefix.size());
      return m;
    }
    return "no error";
  }
};

}  // namespace cosim::test
