#pragma once
// A comparison test's fixture: a fresh directory per test, with helpers that
// write the files a run leaves (CSV, serial log, JSON summary, profile).
#include <filesystem>
#include <fstream>
#include <string>

#include "cosim/comparison.h"
#include "fresh_dir_test.h"

namespace cosim::test {

class CompareDirTest : public FreshDirTest {
 protected:
  std::filesystem::path Write(const std::string& relative, const std::string& text) {
    const std::filesystem::path file = dir_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

  // A run summary as run_report.cpp writes it, one run.
  static std::string Summary(const std::string& outcome, const std::string& metrics_json,
                             const std::string& expectations_json = "", const std::string& csv = "",
                             const std::string& firmware_json = "") {
    return "{\n  \"scenario\": \"s\",\n  \"exit_code\": 0,\n  \"runs\": [\n    {\n      \"label\": \"\",\n"
           "      \"outcome\": \"" +
           outcome +
           "\",\n      \"outcome_detail\": \"ran for 1 s\",\n"
           "      \"exit_code\": " +
           (outcome == "completed" ? "0" : "3") + ",\n      \"csv\": \"" + csv + "\",\n" +
           (firmware_json.empty() ? "" : "      \"firmware\": " + firmware_json + ",\n") + "      \"metrics\": {" +
           metrics_json + "},\n      \"expectations\": [" + expectations_json +
           "],\n      \"notes\": []\n    }\n  ],\n  \"sweep_trends\": []\n}\n";
  }

  static const ComparedQuantity* Find(const std::vector<ComparedQuantity>& qs, const std::string& name) {
    for (const auto& q : qs) {
      if (q.name == name) return &q;
    }
    return nullptr;
  }
};

}  // namespace cosim::test
