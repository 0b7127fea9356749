// The end stops: the cart never passes one, each hit is reported, the cart
// rests against a stop while pushed and leaves when pulled.
#include "plant/track.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plant/plant.h"
#include "quantum.h"

namespace {

// Runs the input for duration_s; fails if the cart is ever beyond a stop at a
// step end or anywhere inside a step (sampled); returns the number of hits.
int RunAndCheck(plant::Plant& p, const plant::ActuatorInput& input, double duration_s) {
  const plant::TrackParams& t = p.params().track;
  int hits = 0;
  const long steps = std::lround(duration_s / kQuantum_s);
  for (long i = 0; i < steps; ++i) {
    p.Advance(kQuantum_s, input);
    hits += static_cast<int>(p.end_stop_events().size());
    for (int k = 0; k <= 4; ++k) {
      const double x = p.StateAt(kQuantum_s * k / 4.0).cart_pos_m;
      EXPECT_LE(x, t.max_cart_pos_m);
      EXPECT_GE(x, t.min_cart_pos_m);
      if (x > t.max_cart_pos_m || x < t.min_cart_pos_m) return -1;
    }
  }
  return hits;
}

TEST(Track, CartPushedAtFullForceNeverPassesTheFarStop) {
  plant::Plant p(plant::Table1(), plant::HangingAtRest(0.0));
  EXPECT_EQ(RunAndCheck(p, plant::IdealForce{12.0}, 2.0), 1);
  EXPECT_EQ(p.contact(), plant::EndStop::kMax);
  EXPECT_EQ(p.state().cart_pos_m, p.params().track.max_cart_pos_m);
  EXPECT_EQ(p.state().cart_vel_m_per_s, 0.0);
}

TEST(Track, HitIsReportedWithItsTimeAndSpeed) {
  plant::Plant p(plant::Table1(), plant::HangingAtRest(0.0));
  const plant::TrackParams& t = p.params().track;
  for (int i = 0; i < 100000; ++i) {
    p.Advance(kQuantum_s, plant::IdealForce{-5.0});
    if (!p.end_stop_events().empty()) break;
  }
  ASSERT_EQ(p.end_stop_events().size(), 1u);
  const plant::EndStopEvent hit = p.end_stop_events()[0];
  EXPECT_EQ(hit.stop, plant::EndStop::kMin);
  EXPECT_GT(hit.t_s, 0.0);
  EXPECT_LE(hit.t_s, kQuantum_s);
  // Just before the hit the cart is at the stop, moving at the reported speed.
  const plant::State at = p.StateAt(hit.t_s);
  EXPECT_NEAR(at.cart_pos_m, t.min_cart_pos_m, 1e-12);
  EXPECT_NEAR(-at.cart_vel_m_per_s, hit.impact_speed_m_per_s, 1e-9);
  // Roughly sqrt(2 a d) for the 5 cm run at ~5 N / 0.6 kg (the pendulum sways).
  EXPECT_NEAR(hit.impact_speed_m_per_s, std::sqrt(2 * 5.0 / 0.6046 * 0.05), 0.15);
}

TEST(Track, ImpactKeepsThePendulumsAngularMomentumAboutThePivot) {
  plant::State start = plant::HangingAtRest(0.0);
  start.theta_rad += 0.8;
  plant::Plant p(plant::Table1(), start);
  for (int i = 0; i < 100000 && p.end_stop_events().empty(); ++i) p.Advance(kQuantum_s, plant::IdealForce{8.0});
  ASSERT_EQ(p.end_stop_events().size(), 1u);
  // Find the knot at the impact: the piece ending there and the next one.
  const plant::StepTrace& step = p.last_step();
  const double t_hit = p.end_stop_events()[0].t_s;
  std::size_t k = 0;
  while (k < step.size() && step[k].t1_s < t_hit) ++k;
  ASSERT_LT(k + 1, step.size());
  const auto& cp = p.params().cart_pendulum;
  auto p_theta = [&](const plant::StateVector& y) {
    return -cp.pole_mass_kg * cp.pivot_to_com_m * std::cos(y[2]) * y[1] + plant::PivotInertia_kg_m2(cp) * y[3];
  };
  const plant::StateVector before = step[k].y1, after = step[k + 1].y0;
  EXPECT_GT(before[1], 0.1);
  EXPECT_EQ(after[1], 0.0);
  EXPECT_NEAR(p_theta(after), p_theta(before), 1e-12);
  EXPECT_NE(after[3], before[3]);
}

TEST(Track, HitTimeAndSpeedAreThoseOfUniformAcceleration) {
  // Negligible pendulum, 6 N on the cart from rest: x = F t^2 / (2 M) until the stop.
  plant::PlantParams params = plant::Table1();
  params.cart_pendulum.pole_mass_kg = 1e-9;
  params.cart_pendulum.pole_inertia_com_kg_m2 = 1e-12;
  plant::Plant p(params, plant::HangingAtRest(0.0));
  const double mass = params.cart_pendulum.cart_mass_kg + params.cart_pendulum.pole_mass_kg;
  const double force = 6.0;
  const double t_hit = std::sqrt(2.0 * mass * params.track.max_cart_pos_m / force);
  long step = 0;
  for (; step < 100000 && p.end_stop_events().empty(); ++step) p.Advance(kQuantum_s, plant::IdealForce{force});
  ASSERT_EQ(p.end_stop_events().size(), 1u);
  const plant::EndStopEvent hit = p.end_stop_events()[0];
  EXPECT_NEAR(double(step - 1) * kQuantum_s + hit.t_s, t_hit, 1e-9);
  EXPECT_NEAR(hit.impact_speed_m_per_s / (force / mass * t_hit), 1.0, 1e-8);
  // The trace is continuous in position through the hit and ends on the stop.
  EXPECT_NEAR(p.StateAt(hit.t_s).cart_pos_m, params.track.max_cart_pos_m, 1e-12);
  EXPECT_EQ(p.state().cart_pos_m, params.track.max_cart_pos_m);
  EXPECT_DOUBLE_EQ(p.last_step().duration_s(), kQuantum_s);
}

TEST(Track, BouncyStopsReboundAndTheCartStillNeverPasses) {
  plant::PlantParams params = plant::Table1();
  params.track.restitution = 0.5;
  plant::Plant p(params, plant::HangingAtRest(0.0));
  // Push into the far stop, then coast back and forth between the stops.
  const int hits = RunAndCheck(p, plant::IdealForce{12.0}, 0.5);
  EXPECT_GE(hits, 2);
  EXPECT_GE(RunAndCheck(p, plant::IdealForce{-12.0}, 1.0), 1);
}

TEST(Track, MotorDrivenCartStopsAtTheStopAndLeavesWhenReversed) {
  plant::Plant p(plant::Table1(), plant::HangingAtRest(0.3));
  EXPECT_EQ(RunAndCheck(p, plant::AverageBridge{1.0, true, false}, 1.0), 1);
  EXPECT_EQ(p.contact(), plant::EndStop::kMax);
  EXPECT_GT(p.state().motor_current_a, 1.0);  // stalled against the stop
  EXPECT_EQ(RunAndCheck(p, plant::AverageBridge{1.0, false, true}, 0.1), 0);
  EXPECT_FALSE(p.contact().has_value());
  EXPECT_LT(p.state().cart_pos_m, p.params().track.max_cart_pos_m - 0.01);
}

}  // namespace
