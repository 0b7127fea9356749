#pragma once
// The foreign_rig fixture's wiring: a firmware unlike ours (encoder on
// INT3/INT2 read from PIND, Timer1 fast PWM at 4 kHz on pin 11, the control law
// in a 200 Hz Timer3 handler, a main() that only sleeps), pushed at the tip at
// 0.2 s so that the encoder and the bridge both work.
#include "cosim/scenario.h"
#include "fixture_path.h"

namespace cosim::test {

inline Scenario ForeignRigScenario(double duration_s) {
  Scenario s;
  s.name = "foreign_rig";
  s.firmware = FixtureElf("foreign_rig");
  s.duration_s = duration_s;
  s.recording.serial_log = false;
  s.wiring.encoder_a = {'D', 3, 18};
  s.wiring.encoder_b = {'D', 2, 19};
  s.wiring.motor_ena = {'B', 5, 11};
  s.wiring.motor_in1 = {'A', 2, 24};
  s.wiring.motor_in2 = {'A', 3, 25};
  s.wiring.sonar_trig = {'C', 7, 30};
  s.wiring.sonar_echo = {'C', 6, 31};
  TimedStep push;
  push.anchor = TimedStep::Anchor::kAt;
  push.time_s = 0.2;
  DisturbStep d;
  d.force_n = 0.5;
  d.duration_s = 0.05;
  d.point = ForcePoint::kPendulumTip;
  push.action = d;
  s.steps.push_back(push);
  return s;
}

}  // namespace cosim::test
