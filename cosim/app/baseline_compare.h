#pragma once
// One comparison of a run against a baseline run, as `cosim compare` and
// `cosim run --baseline` / `--baseline-firmware` do it: printed, written as
// <stem>.compare.json and .compare.junit.xml (and with `plot` a PNG of both
// runs with the divergence marked).
#include <filesystem>

#include "cosim/compare_config.h"

namespace cosim::app {

struct CompareRequest {
  std::filesystem::path baseline_dir;  // A
  std::filesystem::path run_dir;       // B
  CompareConfig config;
  std::filesystem::path json;   // empty: <run_dir>/<B's stem>.compare.json
  std::filesystem::path junit;  // empty: <run_dir>/<B's stem>.compare.junit.xml
  bool plot = false;            // <run_dir>/<B's stem>.compare.png
};

// kExitOk (within every tolerance), kExitExpectationFailed (a tolerance
// exceeded) or kExitInvalidInput (a missing or malformed input, a failed
// write), with the one-line message on stderr.
int CompareAndReport(const CompareRequest& request);

}  // namespace cosim::app
