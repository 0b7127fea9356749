#pragma once
// What core_speed_stock and core_speed_cosim share: their command line
//   --case NAME --firmware PATH --seconds S [--scenario plain|release]
// the process CPU clock they time with, and the one line each prints for
// compare.sh. Nothing here touches simavr: the two executables link
// different simavr builds (stock and patched), which define the same symbols.
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

namespace core_speed {

inline constexpr double kFcpuHz = 16e6;

struct Args {
  std::string case_name;   // stock_bare, reference_bare, fast_bare, cosim_reference, cosim_fast
  std::string firmware;    // ELF path
  double seconds = 0.0;    // simulated seconds to run
  std::string scenario = "plain";  // full cosim only: plain (no steps) or release (hold, let go at 2 s)
};

// Nothing on a bad command line (after printing why).
inline std::optional<Args> ParseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--case") == 0 && has_value) {
      a.case_name = argv[++i];
    } else if (std::strcmp(argv[i], "--firmware") == 0 && has_value) {
      a.firmware = argv[++i];
    } else if (std::strcmp(argv[i], "--seconds") == 0 && has_value) {
      a.seconds = std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--scenario") == 0 && has_value) {
      a.scenario = argv[++i];
    } else {
      a.case_name.clear();
      break;
    }
  }
  if (a.case_name.empty() || a.firmware.empty() || a.seconds <= 0.0 ||
      (a.scenario != "plain" && a.scenario != "release")) {
    std::fprintf(stderr, "usage: %s --case NAME --firmware ELF --seconds S [--scenario plain|release]\n", argv[0]);
    return std::nullopt;
  }
  return a;
}

// Per CPU second of this process: the machine is shared, and wall time
// depends on the other processes' load.
inline double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

// The one line compare.sh reads (key=value, space separated).
inline void PrintResult(const Args& a, unsigned long long cycles, double cpu_s, const std::string& outcome) {
  std::printf("core_speed case=%s firmware=%s simulated_cycles=%llu cpu_s=%.4f mhz=%.2f outcome=%s\n",
              a.case_name.c_str(), a.firmware.c_str(), cycles, cpu_s, double(cycles) / cpu_s / 1e6,
              outcome.c_str());
}

}  // namespace core_speed
