#include "plant/encoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "plant/plant.h"
#include "quantum.h"

namespace {

constexpr double kRadPerCount = 2.0 * std::numbers::pi / 2400.0;

// A one-piece step with theta following the Hermite cubic through the given
// ends; the other components at rest.
plant::StepTrace OnePieceStep(double theta0, double rate0, double theta1, double rate1, double dt_s) {
  plant::TracePiece piece;
  piece.t0_s = 0.0;
  piece.t1_s = dt_s;
  piece.y0[2] = theta0;
  piece.f0[2] = rate0;
  piece.y0[3] = rate0;
  piece.y1[2] = theta1;
  piece.f1[2] = rate1;
  piece.y1[3] = rate1;
  plant::StepTrace step;
  step.Reset(piece.y0);
  step.Append(piece);
  return step;
}

TEST(Encoder, PaperConventionHangingIsMinus1200UprightIsZero) {
  const plant::Encoder enc(plant::EncoderParams{});
  EXPECT_EQ(enc.counts_per_rev(), 2400);
  EXPECT_EQ(enc.Count(-std::numbers::pi), -1200);
  EXPECT_EQ(enc.Count(0.0), 0);
  EXPECT_EQ(enc.Count(+std::numbers::pi), 1200);
  EXPECT_EQ(enc.Count(0.6 * kRadPerCount), 1);  // anticlockwise positive
  EXPECT_EQ(enc.Count(-0.6 * kRadPerCount), -1);
  EXPECT_EQ(enc.Count(0.4 * kRadPerCount), 0);  // rest positions sit mid-count
}

TEST(Encoder, QuadratureIsGrayCodedWithBLeadingACountingUp) {
  bool a = false, b = false;
  const bool expected[4][2] = {{false, false}, {false, true}, {true, true}, {true, false}};
  for (int c = -8; c < 8; ++c) {
    plant::Encoder::QuadratureLevels(c, a, b);
    const int phase = ((c % 4) + 4) % 4;
    EXPECT_EQ(a, expected[phase][0]) << c;
    EXPECT_EQ(b, expected[phase][1]) << c;
  }
}

struct GlobalEdge {
  double t_s;
  plant::EncoderEdge edge;
};

// Spins the frictionless Table I pendulum once over the top from hanging.
std::vector<GlobalEdge> OneRevolution(plant::Encoder& enc, plant::Plant& plant, double& step_end_mismatch) {
  std::vector<GlobalEdge> all;
  plant::EncoderEdges edges;
  step_end_mismatch = 0;
  long step = 0;
  while (plant.state().theta_rad < std::numbers::pi) {
    plant.Advance(kQuantum_s, plant::IdealForce{0.0});
    enc.CountChangesInStep(plant.last_step(), edges);
    for (const plant::EncoderEdge& e : edges) {
      EXPECT_GT(e.t_s, 0.0);
      EXPECT_LE(e.t_s, kQuantum_s);
      // Each edge sits on a count boundary of the interpolated angle.
      const double position = plant.StateAt(e.t_s).theta_rad / kRadPerCount;
      EXPECT_NEAR(position, e.count - 0.5, 1e-6);
      all.push_back({double(step) * kQuantum_s + e.t_s, e});
    }
    const int end_count =
        edges.size ? edges.edges[edges.size - 1].count : (all.empty() ? -1200 : all.back().edge.count);
    step_end_mismatch += std::abs(end_count - enc.Count(plant.state().theta_rad));
    ++step;
  }
  return all;
}

TEST(Encoder, FullRevolutionGives2400StrictlyOrderedEdges) {
  plant::State start = plant::HangingAtRest(0.2);
  start.theta_dot_rad_per_s = 15.0;  // over the top needs ~12.7 rad/s with the cart free
  plant::Plant plant(plant::Table1(), start);
  plant::Encoder enc(plant::EncoderParams{});
  double mismatch = 0;
  const std::vector<GlobalEdge> all = OneRevolution(enc, plant, mismatch);
  ASSERT_EQ(all.size(), 2400u + (enc.Count(plant.state().theta_rad) - 1200));
  EXPECT_EQ(mismatch, 0);
  int count = -1200;
  bool a = false, b = false;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(all[i - 1].t_s, all[i].t_s);
    }
    EXPECT_EQ(all[i].edge.count, ++count);
    // Exactly one line moves per edge.
    EXPECT_EQ(int(all[i].edge.a != a) + int(all[i].edge.b != b), 1);
    a = all[i].edge.a;
    b = all[i].edge.b;
  }
  EXPECT_EQ(all[2399].edge.count, 1200);
}

TEST(Encoder, ReversalInsideOneStepGivesTheCountsOfTheInterpolatedPath) {
  // Up 2.6 counts then back down to -1.3 counts within one 10 us step.
  const double dt = kQuantum_s;
  const plant::StepTrace step =
      OnePieceStep(0.2 * kRadPerCount, 12.0 * kRadPerCount / dt, -1.3 * kRadPerCount, -14.0 * kRadPerCount / dt, dt);
  plant::Encoder enc(plant::EncoderParams{});
  plant::EncoderEdges edges;
  enc.CountChangesInStep(step, edges);
  // Reference: the distinct counts along a dense sampling of the same path.
  std::vector<int> reference;
  int last = enc.Count(step.start()[2]);
  for (int i = 1; i <= 100000; ++i) {
    const int c = enc.Count(step.StateAt(dt * i / 100000.0).theta_rad);
    if (c != last) reference.push_back(c);
    last = c;
  }
  ASSERT_GE(reference.size(), 4u);  // the path does go up and come back
  ASSERT_EQ(edges.size, reference.size());
  for (std::size_t i = 0; i < edges.size; ++i) {
    EXPECT_EQ(edges.edges[i].count, reference[i]);
    if (i > 0) {
      EXPECT_LT(edges.edges[i - 1].t_s, edges.edges[i].t_s);
    }
  }
  EXPECT_EQ(edges.edges[edges.size - 1].count, enc.Count(step.end()[2]));
  EXPECT_EQ(edges.edges[edges.size - 1].count, -1);
}

TEST(Encoder, SmallOscillationEdgesTrackTheCountAtEveryStepEnd) {
  plant::State start = plant::HangingAtRest(0.2);
  start.theta_rad += 3.3 * kRadPerCount;  // turning points inside steps, over and over
  plant::Plant plant(plant::Table1(), start);
  plant::Encoder enc(plant::EncoderParams{});
  plant::EncoderEdges edges;
  int count = enc.Count(start.theta_rad);
  int reversals = 0, previous_dir = 0;
  for (int i = 0; i < 200000; ++i) {  // 2 s, two periods
    plant.Advance(kQuantum_s, plant::IdealForce{0.0});
    enc.CountChangesInStep(plant.last_step(), edges);
    for (const plant::EncoderEdge& e : edges) {
      const int dir = e.count - count;
      ASSERT_EQ(std::abs(dir), 1);
      reversals += previous_dir != 0 && dir != previous_dir;
      previous_dir = dir;
      count = e.count;
    }
    ASSERT_EQ(count, enc.Count(plant.state().theta_rad)) << "step " << i;
  }
  EXPECT_GE(reversals, 3);
}

TEST(Encoder, PhaseErrorShiftsTheBEdges) {
  // Constant rate: 8 counts in the step, so the A->B and B->A gaps show the shift.
  plant::EncoderParams params;
  params.b_phase_error_deg = 30.0;  // B edges 1/3 count late
  plant::Encoder enc(params);
  const double rate = 8.0 * kRadPerCount / kQuantum_s;
  const plant::StepTrace step = OnePieceStep(0.0, rate, 8.0 * kRadPerCount, rate, kQuantum_s);
  plant::EncoderEdges edges;
  enc.CountChangesInStep(step, edges);
  ASSERT_EQ(edges.size, 8u);
  const double count_time = kQuantum_s / 8.0;
  for (std::size_t i = 0; i + 1 < edges.size; ++i) {
    const double gap = edges.edges[i + 1].t_s - edges.edges[i].t_s;
    const bool a_then_b = edges.edges[i].count % 2 == 0;  // even counts are A edges, odd ones B
    EXPECT_NEAR(gap / count_time, a_then_b ? 4.0 / 3.0 : 2.0 / 3.0, 1e-9);
  }
}

TEST(Encoder, JitterMovesEdgesButKeepsThemOrderedInsideTheStepAndIsSeeded) {
  plant::EncoderParams params;
  params.edge_jitter_s = 0.2e-6;
  const double rate = 8.0 * kRadPerCount / kQuantum_s;
  const plant::StepTrace step = OnePieceStep(0.0, rate, 8.0 * kRadPerCount, rate, kQuantum_s);
  plant::Encoder ideal(plant::EncoderParams{}), a(params, plant::Rng(5, 1)), b(params, plant::Rng(5, 1)),
      c(params, plant::Rng(6, 1));
  plant::EncoderEdges e_ideal, e_a, e_b, e_c;
  ideal.CountChangesInStep(step, e_ideal);
  a.CountChangesInStep(step, e_a);
  b.CountChangesInStep(step, e_b);
  c.CountChangesInStep(step, e_c);
  ASSERT_EQ(e_a.size, e_ideal.size);
  double moved = 0;
  int differs_from_other_seed = 0;
  for (std::size_t i = 0; i < e_a.size; ++i) {
    EXPECT_EQ(e_a.edges[i].t_s, e_b.edges[i].t_s);
    differs_from_other_seed += e_a.edges[i].t_s != e_c.edges[i].t_s;
    EXPECT_GT(e_a.edges[i].t_s, 0.0);
    EXPECT_LE(e_a.edges[i].t_s, kQuantum_s);
    if (i > 0) {
      EXPECT_LT(e_a.edges[i - 1].t_s, e_a.edges[i].t_s);
    }
    EXPECT_EQ(e_a.edges[i].count, e_ideal.edges[i].count);
    moved += std::abs(e_a.edges[i].t_s - e_ideal.edges[i].t_s);
  }
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved / double(e_a.size), 5 * params.edge_jitter_s);
  EXPECT_GT(differs_from_other_seed, 0);
}

TEST(Encoder, DarkSlotDropsOneAPulsePerRevolution) {
  plant::EncoderParams params;
  params.dark_slot_a = 123;
  plant::Encoder enc(params);
  // One revolution at constant rate, 240 counts per step.
  const double rate = 240.0 * kRadPerCount / kQuantum_s;
  plant::EncoderEdges edges;
  int a_edges = 0, b_edges = 0;
  bool a = false, b = false;
  enc.Levels(-std::numbers::pi, a, b);
  for (int s = 0; s < 10; ++s) {
    const double th0 = -std::numbers::pi + s * 240.0 * kRadPerCount;
    enc.CountChangesInStep(OnePieceStep(th0, rate, th0 + 240.0 * kRadPerCount, rate, kQuantum_s), edges);
    for (const plant::EncoderEdge& e : edges) {
      a_edges += e.a != a;
      b_edges += e.b != b;
      a = e.a;
      b = e.b;
    }
  }
  EXPECT_EQ(b_edges, 1200);
  EXPECT_EQ(a_edges, 1200 - 2);
}

TEST(Encoder, BadParametersAreRejected) {
  plant::EncoderParams params;
  params.b_phase_error_deg = 60.0;
  EXPECT_THROW(plant::Encoder{params}, std::invalid_argument);
  params = {};
  params.dark_slot_a = 600;
  EXPECT_THROW(plant::Encoder{params}, std::invalid_argument);
}

}  // namespace
