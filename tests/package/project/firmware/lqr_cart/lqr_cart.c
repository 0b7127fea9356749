/*
 * lqr_cart: a balancing controller for a cart-pole that is not the paper's rig,
 * written as someone outside the project would: bare avr-libc, no Arduino core.
 *
 * The rig (the scenario's plant overrides): cart 0.85 kg, GT2 pulley r = 9 mm,
 * 6.3:1 gearbox, the same motor, pole and bridge as the kit; a 1024-line
 * encoder read x4 (4096 counts/rev); the sonar 20 cm behind the track origin.
 *
 * Wiring (Arduino Mega pin numbers):
 *   encoder A  19 (PD2/INT2)   encoder B  18 (PD3/INT3)   both edges, decoded from PIND
 *   bridge IN1 11 (PB5/OC1A)   bridge IN2 12 (PB6/OC1B)   Timer1 fast PWM, 4 kHz
 *   bridge ENA  8 (PH5)        held high: the off part of each period brakes
 *                               (IN1 = IN2 = 0) instead of coasting, so the mean
 *                               voltage is duty * supply without coast's dead zone
 *   sonar TRIG 30 (PC7)        sonar ECHO 49 (PL0/ICP4), timed by Timer4 input capture
 *
 * Loop: Timer3 in CTC mode raises a 250 Hz tick; main() sleeps until it, then
 * estimates the state and applies u = -K x (x = 0: the track origin). Every
 * 16th tick (64 ms, just above the HC-SR04's 60 ms cycle) it pings the sonar.
 *
 * Sign conventions (the plant's): theta = 0 upright, growing with the encoder
 * count; the cart's x grows away from the sonar; a positive bridge voltage
 * (IN1 driven) pushes the cart towards +x.
 *
 * Gains. The plant linearised about upright with the terminal voltage as input
 * (plant::LinearizeUprightVoltage for this rig, current eliminated
 * quasi-statically, rotor inertia and back-EMF included), state
 * [x m, x' m/s, theta rad, theta' rad/s]:
 *       | 0    1         0        0      |        | 0     |
 *   A = | 0  -18.2437    0.2492  -0.0001 |    B = | 0.9324|
 *       | 0    0         0        1      |        | 0     |
 *       | 0  -72.0098   39.7045  -0.0114 |        | 3.6803|
 * open-loop poles 0, -18.30, -6.19, +6.24 1/s. Continuous LQR
 * (cosim::SolveLqr, Hamiltonian + Newton-Kleinman) with Q = diag(100, 1,
 * 1000, 10) and R = 1 V^-2 gives
 *   K = [-10.00  -43.31  98.95  15.34]   (V/m, V s/m, V/rad, V s/rad),
 * closed-loop poles -21.5, -8.43, -3.89, -0.51 1/s. The 250 Hz loop
 * (1571 rad/s) is over 70 times faster than the fastest of them, so the
 * continuous design is used as is.
 *
 * Estimation. theta from the count (wrapped to +-pi: the power-on frame is
 * hanging = -pi); theta' a first-order filtered difference (tau 8 ms). The
 * sonar gives x only every 64 ms, so x and x' come from the model's cart row
 * (x'' = A[1] . state + B[1] u, strongly damped by the back-EMF) run every
 * tick on the applied voltage and pulled towards each sonar reading
 * (per echo: x += 0.5 e, x' += 2.0 1/s * e for the innovation e in m).
 *
 * Arming: the gains feed x' back positively, so the firmware waits for the
 * pole to be held still near upright (200 ms) and balances from the moment it
 * moves on its own; past 30 deg it gives up and waits again.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>
#include <util/delay.h>

#define TICK_HZ 250.0f
#define PWM_TOP 3999u              /* 16 MHz / 4000 = 4 kHz */
#define SUPPLY_V 12.0f
#define COUNTS_PER_REV 4096.0f
#define PI_F 3.14159265f
#define SONAR_EVERY_TICKS 16u        /* 64 ms: never sooner than the 60 ms cycle */
#define ECHO_TICK_S 0.5e-6f        /* Timer4 at clk/8 */
#define SOUND_M_PER_S 343.42f      /* 331.3 + 0.606 * 20 degC */
#define SONAR_BEHIND_ORIGIN_M 0.20f
#define CART_FACE_OFFSET_M 0.05f
#define ARM_WINDOW_RAD (3.0f * PI_F / 180.0f)
#define ARM_TICKS 50u              /* 200 ms still inside the window: held */
#define RELEASE_COUNTS 2           /* 3 mrad from where the hand held it: let go */
#define GIVE_UP_RAD (30.0f * PI_F / 180.0f)

static const float kGain[4] = {-10.00f, -43.31f, 98.95f, 15.34f};
/* The model's cart row, per the comment above. */
static const float kCartDamping = -18.2437f, kCartTheta = 0.2492f, kCartInput = 0.9324f;

volatile int32_t pole_counts;      /* x4, 0 at power-on */
static volatile uint8_t last_ab;
static volatile uint8_t tick_pending;
static volatile uint16_t echo_rise;
static volatile uint16_t echo_width_ticks;
static volatile uint8_t echo_ready;

struct estimate {
  float x_m, v_m_per_s, theta_rad, rate_rad_per_s;
};

static void decode_quadrature(void) {
  const uint8_t port = PIND;
  const uint8_t ab = (uint8_t)((((port >> PD2) & 1u) << 1) | ((port >> PD3) & 1u));
  /* index = previous AB << 2 | new AB; B leads A counting up (theta growing):
     00 -> 01 -> 11 -> 10 -> 00. */
  static const int8_t step[16] = {0, 1, -1, 0, -1, 0, 0, 1, 1, 0, 0, -1, 0, -1, 1, 0};
  pole_counts += step[(last_ab << 2) | ab];
  last_ab = ab;
}
ISR(INT2_vect) { decode_quadrature(); }
ISR(INT3_vect) { decode_quadrature(); }

ISR(TIMER3_COMPA_vect) { tick_pending = 1; }

ISR(TIMER4_CAPT_vect) {
  const uint16_t at = ICR4;
  if (TCCR4B & _BV(ICES4)) {
    echo_rise = at;
    TCCR4B &= (uint8_t)~_BV(ICES4);
  } else {
    echo_width_ticks = (uint16_t)(at - echo_rise);
    echo_ready = 1;
    TCCR4B |= _BV(ICES4);
  }
  TIFR4 = _BV(ICF4);  /* an edge change can set the flag spuriously */
}

static void apply_voltage(float volts) {
  if (volts > SUPPLY_V) volts = SUPPLY_V;
  if (volts < -SUPPLY_V) volts = -SUPPLY_V;
  const uint16_t duty = (uint16_t)((volts >= 0 ? volts : -volts) * ((float)PWM_TOP / SUPPLY_V));
  /* The idle channel is disconnected from the timer and held low. */
  if (volts >= 0) {
    TCCR1A = (uint8_t)((TCCR1A & ~(_BV(COM1B1) | _BV(COM1A1))) | _BV(COM1A1));
    OCR1A = duty;
  } else {
    TCCR1A = (uint8_t)((TCCR1A & ~(_BV(COM1B1) | _BV(COM1A1))) | _BV(COM1B1));
    OCR1B = duty;
  }
}

static float wrapped_angle(int32_t counts) {
  float theta = (float)counts * (2.0f * PI_F / COUNTS_PER_REV) - PI_F;
  while (theta > PI_F) theta -= 2.0f * PI_F;
  while (theta <= -PI_F) theta += 2.0f * PI_F;
  return theta;
}

static void ping_sonar(void) {
  PORTC |= _BV(PC7);
  _delay_us(12);
  PORTC &= (uint8_t)~_BV(PC7);
}

static void setup_hardware(void) {
  DDRB |= _BV(DDB5) | _BV(DDB6);
  PORTB &= (uint8_t)~(_BV(PB5) | _BV(PB6));
  DDRH |= _BV(DDH5);
  PORTH |= _BV(PH5);
  DDRC |= _BV(DDC7);
  /* Timer1: fast PWM, TOP = ICR1 (mode 14), no prescaler. */
  ICR1 = PWM_TOP;
  OCR1A = 0;
  OCR1B = 0;
  TCCR1A = _BV(WGM11);
  TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS10);
  /* Timer3: CTC at 250 Hz (16 MHz / 64 / 1000). */
  OCR3A = 999;
  TCCR3B = _BV(WGM32) | _BV(CS31) | _BV(CS30);
  TIMSK3 = _BV(OCIE3A);
  /* Timer4: free-running at clk/8, capture on ICP4 rising first, noise canceller. */
  TCCR4A = 0;
  TCCR4B = _BV(ICNC4) | _BV(ICES4) | _BV(CS41);
  TIFR4 = _BV(ICF4);
  TIMSK4 = _BV(ICIE4);
  /* Encoder: any edge on INT2 and INT3. */
  last_ab = (uint8_t)((((PIND >> PD2) & 1u) << 1) | ((PIND >> PD3) & 1u));
  EICRA = _BV(ISC20) | _BV(ISC30);
  EIFR = _BV(INTF2) | _BV(INTF3);
  EIMSK = _BV(INT2) | _BV(INT3);
}

int main(void) {
  setup_hardware();
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();

  const float dt_s = 1.0f / TICK_HZ;
  const float rate_alpha = dt_s / (0.008f + dt_s);
  struct estimate est = {0.0f, 0.0f, wrapped_angle(0), 0.0f};
  float applied_v = 0.0f;
  uint8_t sonar_seen = 0;
  uint16_t ticks = 0, still_ticks = 0;
  int32_t held_counts = 0;
  enum { kWaitHeld, kWaitRelease, kBalancing } phase = kWaitHeld;

  for (;;) {
    cli();
    while (!tick_pending) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
      cli();
    }
    tick_pending = 0;
    const int32_t counts = pole_counts;
    const uint8_t have_echo = echo_ready;
    const uint16_t width = echo_width_ticks;
    echo_ready = 0;
    sei();

    /* Pendulum: angle from the count, rate filtered. */
    const float theta = wrapped_angle(counts);
    float dtheta = theta - est.theta_rad;
    if (dtheta > PI_F) dtheta -= 2.0f * PI_F;
    if (dtheta < -PI_F) dtheta += 2.0f * PI_F;
    est.rate_rad_per_s += rate_alpha * (dtheta / dt_s - est.rate_rad_per_s);
    est.theta_rad = theta;

    /* Cart: the model's prediction on the voltage applied last tick ... */
    const float accel = kCartDamping * est.v_m_per_s + kCartTheta * est.theta_rad + kCartInput * applied_v;
    est.x_m += est.v_m_per_s * dt_s;
    est.v_m_per_s += accel * dt_s;
    /* ... corrected by each echo. */
    if (have_echo) {
      const float distance_m = (float)width * ECHO_TICK_S * SOUND_M_PER_S * 0.5f;
      const float x_m = distance_m + CART_FACE_OFFSET_M - SONAR_BEHIND_ORIGIN_M;
      if (!sonar_seen) {
        est.x_m = x_m;
        sonar_seen = 1;
      } else {
        const float innovation = x_m - est.x_m;
        est.x_m += 0.5f * innovation;
        est.v_m_per_s += 2.0f * innovation;
      }
    }

    /* Arming. The gains feed the cart's velocity back positively (the
       pendulum's coupling is what makes the loop stable), so driving while a
       hand holds the pole only runs the cart into a stop. Wait until the pole
       sits still near upright for 200 ms (held), then arm at the first sign
       of it moving on its own (let go); drop out past 30 deg. */
    const float abs_theta = est.theta_rad >= 0 ? est.theta_rad : -est.theta_rad;
    switch (phase) {
      case kWaitHeld:
        if (abs_theta < ARM_WINDOW_RAD && counts == held_counts) {
          if (++still_ticks >= ARM_TICKS && sonar_seen) phase = kWaitRelease;
        } else {
          still_ticks = 0;
          held_counts = counts;
        }
        break;
      case kWaitRelease: {
        const int32_t moved = counts - held_counts;
        if (abs_theta >= ARM_WINDOW_RAD) {
          phase = kWaitHeld;
          still_ticks = 0;
        } else if (moved >= RELEASE_COUNTS || moved <= -RELEASE_COUNTS) {
          phase = kBalancing;
        }
        break;
      }
      case kBalancing:
        if (abs_theta > GIVE_UP_RAD) {
          phase = kWaitHeld;
          still_ticks = 0;
        }
        break;
    }

    applied_v = 0.0f;
    if (phase == kBalancing) {
      applied_v = -(kGain[0] * est.x_m + kGain[1] * est.v_m_per_s + kGain[2] * est.theta_rad +
                    kGain[3] * est.rate_rad_per_s);
      if (applied_v > SUPPLY_V) applied_v = SUPPLY_V;
      if (applied_v < -SUPPLY_V) applied_v = -SUPPLY_V;
    }
    apply_voltage(applied_v);

    if (++ticks >= SONAR_EVERY_TICKS) {
      ticks = 0;
      ping_sonar();
    }
  }
}
