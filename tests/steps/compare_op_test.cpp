// One meaning per comparison key, for wait conditions and expectations alike.
#include "cosim/compare_op.h"

#include <gtest/gtest.h>

#include <limits>

#include "cosim/parameter_path.h"
#include "cosim/timed_faults.h"

namespace cosim {
namespace {

TEST(CompareOp, EveryKeyNamesOneComparison) {
  struct Case {
    const char* key;
    CompareOp op;
    const char* symbol;
    bool minus_two_vs_one;  // Compare(op, -2, 1)
  };
  const Case cases[] = {{"below", CompareOp::kBelow, "<", true},
                        {"above", CompareOp::kAbove, ">", false},
                        {"at_most", CompareOp::kAtMost, "<=", true},
                        {"at_least", CompareOp::kAtLeast, ">=", false},
                        {"abs_below", CompareOp::kAbsBelow, "abs<", false},
                        {"abs_above", CompareOp::kAbsAbove, "abs>", true}};
  for (const Case& c : cases) {
    EXPECT_EQ(CompareOpFromKey(c.key), c.op) << c.key;
    EXPECT_EQ(CompareSymbol(c.op), c.symbol) << c.key;
    EXPECT_EQ(Compare(c.op, -2.0, 1.0), c.minus_two_vs_one) << c.key;
  }
  EXPECT_TRUE(Compare(CompareOp::kAtMost, 1.0, 1.0));
  EXPECT_FALSE(Compare(CompareOp::kBelow, 1.0, 1.0));
}

// The model runner used to take any operator it did not know for abs>: an
// unknown key has no comparison at all (the loader reports it, exit 2).
TEST(CompareOp, AnUnknownKeyIsNoComparison) {
  EXPECT_FALSE(CompareOpFromKey("abs_bellow"));
  EXPECT_FALSE(CompareOpFromKey("abs>"));
  EXPECT_FALSE(CompareOpFromKey(""));
}

TEST(CompareOp, NothingHoldsForAMissingValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (CompareOp op : {CompareOp::kBelow, CompareOp::kAbove, CompareOp::kAtMost, CompareOp::kAtLeast,
                       CompareOp::kAbsBelow, CompareOp::kAbsAbove}) {
    EXPECT_FALSE(Compare(op, nan, 0.0));
  }
}

TEST(ParameterPath, GroupsByPrefix) {
  EXPECT_EQ(SplitParameter("plant.friction.cart_viscous_n_s_per_m").group, ParameterPath::Group::kPlant);
  EXPECT_EQ(SplitParameter("plant.friction.cart_viscous_n_s_per_m").name, "friction.cart_viscous_n_s_per_m");
  EXPECT_EQ(SplitParameter("model.gains.kp_pos").group, ParameterPath::Group::kModel);
  EXPECT_EQ(SplitParameter("model.gains.kp_pos").name, "gains.kp_pos");
  EXPECT_EQ(SplitParameter("sensors.sonar.jitter_sigma_s").name, "sonar.jitter_sigma_s");
  EXPECT_EQ(SplitParameter("encoder.ppr").group, ParameterPath::Group::kSensors);
  EXPECT_EQ(SplitParameter("encoder.ppr").name, "encoder.ppr");
}

TEST(TimedFaults, EndInTheOrderTheyBegan) {
  constexpr double kHz = 16e6;
  TimedFaults f(kHz);
  FaultStep dropout{FaultKind::kSonarDropout, 0.2};
  FaultStep sag{FaultKind::kMotorSupplySag, 0.1};
  sag.supply_v = 9.0;
  FaultStep stuck{FaultKind::kEncoderChannelStuck, 0.0};  // the rest of the run
  f.Begin(dropout, Cycles{0});
  f.Begin(sag, FromSeconds(0.1, kHz));
  f.Begin(stuck, FromSeconds(0.1, kHz));
  EXPECT_EQ(f.next_end(), FromSeconds(0.2, kHz));
  EXPECT_TRUE(f.Expire(FromSeconds(0.19, kHz)).empty());
  const std::vector<FaultStep> ended = f.Expire(FromSeconds(0.2, kHz));
  ASSERT_EQ(ended.size(), 2u);
  EXPECT_EQ(ended[0].kind, FaultKind::kSonarDropout);
  EXPECT_EQ(ended[1].kind, FaultKind::kMotorSupplySag);
  EXPECT_EQ(f.next_end(), Cycles{~std::uint64_t{0}});
}

}  // namespace
}  // namespace cosim
