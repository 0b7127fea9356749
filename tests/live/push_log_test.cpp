// <stem>.pushes.log: what a replay reads back is exactly what the live run
// gave (the same doubles, cycles and points); a bad line is named.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include <fstream>
#include <stdexcept>

#include "cosim/live/live_server.h"
#include "cosim/live/push_log.h"

namespace cosim::live {
namespace {

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("cosim_push_log_" + std::to_string(::getpid()) + "_" + name);
}

TEST(PushLog, RoundTripsExactly) {
  const std::filesystem::path path = TempFile("round_trip.log");
  const std::vector<PushRecord> written = {{Cycles{160}, {0.1, 0.1, ForcePoint::kPendulumTip}, "push_tip"},
                                           {Cycles{32'000'160}, {-1.0 / 3.0, 0.05, ForcePoint::kCart}, "push_cart"},
                                           {Cycles{32'000'160}, {2e-7, 0.0, ForcePoint::kPendulumCom}, "-"}};
  WritePushLog(path, written);
  const std::vector<PushRecord> read = ReadPushLog(path);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].at, written[i].at);
    EXPECT_EQ(read[i].push.force_n, written[i].push.force_n);
    EXPECT_EQ(read[i].push.duration_s, written[i].push.duration_s);
    EXPECT_EQ(read[i].push.point, written[i].push.point);
    EXPECT_EQ(read[i].label, written[i].label);
  }
  std::filesystem::remove(path);
}

void ExpectRefused(const std::string& text, const std::string& message) {
  const std::filesystem::path path = TempFile("bad.log");
  std::ofstream(path) << "# cycle force_n duration_s point label\n" << text;
  try {
    ReadPushLog(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":" + message);
  }
  std::filesystem::remove(path);
}

TEST(PushLog, ABadLineIsNamed) {
  ExpectRefused("160 0.1 0.1 knee push\n",
                "2: expected 'cycle force_n duration_s cart|tip|com label', got '160 0.1 0.1 knee push'");
  ExpectRefused("160 0.1 -1 tip push\n",
                "2: expected 'cycle force_n duration_s cart|tip|com label', got '160 0.1 -1 tip push'");
  ExpectRefused("320 0.1 0.1 tip a\n160 0.1 0.1 tip b\n", "3: cycle 160 is before the previous line's");
}

TEST(JsonString, EscapesControlAndHighBytes) {
  EXPECT_EQ(JsonString("a\"b\\c\r\n\x01\xe9"), "\"a\\\"b\\\\c\\r\\n\\u0001\\u00e9\"");
}

}  // namespace
}  // namespace cosim::live
