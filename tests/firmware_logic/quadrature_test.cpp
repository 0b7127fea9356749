// x4 decoding: every one of the 16 transitions, direction, a full revolution.
#include "src/quadrature.h"

#include <gtest/gtest.h>

namespace fw {
namespace {

uint8_t State(int a, int b) { return static_cast<uint8_t>((a ? 1 : 0) | (b ? 2 : 0)); }

// Independent of the table: the Gray order (A,B) = 00, 01, 11, 10 is one
// quarter cycle per step with B leading A (anticlockwise, counting up).
int GrayIndex(uint8_t state) {
  const uint8_t order[4] = {State(0, 0), State(0, 1), State(1, 1), State(1, 0)};
  for (int i = 0; i < 4; ++i)
    if (order[i] == state) return i;
  return -1;
}

TEST(Quadrature, EveryTransitionOfTheSixteen) {
  int valid_moves = 0, invalid = 0, still = 0;
  for (uint8_t prev = 0; prev < 4; ++prev) {
    for (uint8_t curr = 0; curr < 4; ++curr) {
      const int quarter_turns = (GrayIndex(curr) - GrayIndex(prev) + 4) % 4;
      const int8_t step = QuadratureStep(prev, curr);
      switch (quarter_turns) {
        case 0:
          EXPECT_EQ(step, 0) << int(prev) << "->" << int(curr);
          ++still;
          break;
        case 1:
          EXPECT_EQ(step, +1) << int(prev) << "->" << int(curr);
          ++valid_moves;
          break;
        case 3:
          EXPECT_EQ(step, -1) << int(prev) << "->" << int(curr);
          ++valid_moves;
          break;
        case 2:
          EXPECT_EQ(step, kQuadratureInvalid) << int(prev) << "->" << int(curr);
          ++invalid;
          break;
      }
    }
  }
  EXPECT_EQ(still, 4);
  EXPECT_EQ(valid_moves, 8);
  EXPECT_EQ(invalid, 4);
}

TEST(Quadrature, BLeadingACountsUpALeadingBCountsDown) {
  QuadratureDecoder dec(State(0, 0), 0);
  dec.Update(State(0, 1));  // B rises first
  dec.Update(State(1, 1));
  dec.Update(State(1, 0));
  dec.Update(State(0, 0));
  EXPECT_EQ(dec.count(), 4);
  dec.Update(State(1, 0));  // A rises first
  dec.Update(State(1, 1));
  EXPECT_EQ(dec.count(), 2);
  EXPECT_EQ(dec.errors(), 0u);
}

TEST(Quadrature, FullRevolutionFromHangingReachesHangingAgain) {
  // 600 lines x 4 edges: from -1200 (hanging) through upright (0) to +1200.
  QuadratureDecoder dec(State(0, 0), -1200);
  const uint8_t cycle[4] = {State(0, 1), State(1, 1), State(1, 0), State(0, 0)};
  for (int line = 0; line < 600; ++line) {
    for (int edge = 0; edge < 4; ++edge) {
      dec.Update(cycle[edge]);
      if (line == 299 && edge == 3) {
        EXPECT_EQ(dec.count(), 0);  // half a turn: upright
      }
    }
  }
  EXPECT_EQ(dec.count(), 1200);
  EXPECT_EQ(WrapToHalfTurn(dec.count(), 2400), -1200);
}

TEST(Quadrature, DoubleStepIsAnErrorAndDoesNotMove) {
  QuadratureDecoder dec(State(0, 0), 10);
  dec.Update(State(1, 1));  // both edges seen at once: direction unknown
  EXPECT_EQ(dec.count(), 10);
  EXPECT_EQ(dec.errors(), 1u);
  dec.Update(State(1, 0));  // decoding resumes from the state actually seen
  EXPECT_EQ(dec.count(), 11);
  dec.Update(State(0, 1));
  EXPECT_EQ(dec.errors(), 2u);
}

TEST(Quadrature, RepeatedStateIsNeitherMoveNorError) {
  QuadratureDecoder dec(State(1, 0), 0);
  dec.Update(State(1, 0));
  EXPECT_EQ(dec.count(), 0);
  EXPECT_EQ(dec.errors(), 0u);
}

TEST(Quadrature, WrapToHalfTurnFoldsWholeTurnsAway) {
  EXPECT_EQ(WrapToHalfTurn(0, 2400), 0);
  EXPECT_EQ(WrapToHalfTurn(-1200, 2400), -1200);
  EXPECT_EQ(WrapToHalfTurn(1199, 2400), 1199);
  EXPECT_EQ(WrapToHalfTurn(1200, 2400), -1200);
  EXPECT_EQ(WrapToHalfTurn(2400, 2400), 0);  // swung up the other way
  EXPECT_EQ(WrapToHalfTurn(-2401, 2400), -1);
  EXPECT_EQ(WrapToHalfTurn(-3600, 2400), -1200);
  EXPECT_EQ(WrapToHalfTurn(24005, 2400), 5);
}

}  // namespace
}  // namespace fw
