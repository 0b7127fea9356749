#pragma once
// The L298N's logic inputs as the firmware drives them: over each quantum,
// the time the bridge spent in each mode of its truth table (plant/l298n.h),
// whichever pins the PWM is on: ENA chopped with IN1/IN2 fixed, ENA high
// (or jumpered) with IN1 or IN2 chopped (drive/brake), or IN1/IN2 in
// anti-phase (locked anti-phase). It measures pin edges, so it is
// indifferent to how the firmware makes the waveform (hardware PWM,
// bit-banging, digitalWrite).
//
// Quanta are the cycle ranges [k q, (k+1) q). Nothing runs per quantum: the
// driver accounts the edges as they come, tells a listener the first time
// the pins change inside a quantum (the engine's plan assumed they would
// not), and answers for a quantum once it is over.
#include <array>
#include <cstdint>

#include "cosim/avr.h"
#include "cosim/edge_predictor.h"
#include "cosim/scenario.h"
#include "plant/actuator_input.h"

namespace cosim {

struct MotorDriverConfig {
  PinRef ena;
  PinRef in1;
  PinRef in2;
  // false: the ENA wire is cut. The L298's enable input sinks 30-100 uA when
  // high (datasheet I_iH), so an open input settles low: the bridge is off.
  bool ena_connected = true;
  // The module's ENA jumper: ENA tied high, the `ena` pin not read.
  bool ena_jumpered = false;
};

// What the bridge did over one quantum: the fraction of it spent in each
// mode (coast the rest).
struct BridgeQuantum {
  double forward = 0.0;
  double reverse = 0.0;
  double brake = 0.0;
  friend bool operator==(const BridgeQuantum&, const BridgeQuantum&) = default;
};

// The effective duty (plant/actuation.h): forward minus reverse time.
inline double EffectiveDuty(const BridgeQuantum& q) noexcept { return q.forward - q.reverse; }
// The plant's averaged bridge for a quantum: the net drive as a duty in its
// direction; conducting with no net drive is braking; otherwise coast.
plant::AverageBridge ToPlantInput(const BridgeQuantum& q) noexcept;

class MotorDriver {
 public:
  // Called from inside simavr, once per quantum in which a pin changed, with
  // that quantum's end: from there on the plant sees something new.
  using ChangeListener = void (*)(void* context, Cycles quantum_end) noexcept;

  MotorDriver(Avr& avr, const MotorDriverConfig& config, Cycles quantum);
  ~MotorDriver();
  MotorDriver(const MotorDriver&) = delete;
  MotorDriver& operator=(const MotorDriver&) = delete;

  void Listen(ChangeListener listener, void* context) noexcept {
    listener_ = listener;
    listener_context_ = context;
  }
  // Subscribes to the pins.
  void Attach();
  // Quantum k, once it is over: the latest quantum that is over, or the one
  // before it if the pins have changed since.
  BridgeQuantum Quantum(std::uint64_t k) const noexcept;
  // The pins now, as a quantum with no change would see them.
  BridgeQuantum Held() const noexcept { return Uniform(Mode()); }

  bool ena() const noexcept { return ena_; }
  bool in1() const noexcept { return in1_; }
  bool in2() const noexcept { return in2_; }
  std::uint64_t ena_rises() const noexcept { return ena_rises_; }
  // The cycle of the next pin edge, if the last ones made a pattern.
  std::optional<Cycles> PredictedEdge() const noexcept { return predictor_.Next(); }

 private:
  static void OnEna(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  static void OnIn1(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  static void OnIn2(avr_irq_t* irq, std::uint32_t value, void* self) noexcept;
  // Moves the accounting to the quantum holding `now`, marks it changed and
  // books the time since the last edge to the mode the pins were in.
  void Changing(Cycles now) noexcept;
  BridgeQuantum Measured() const noexcept;  // the accounted quantum, to its end
  plant::BridgeMode Mode() const noexcept;  // of the pins now
  static BridgeQuantum Uniform(plant::BridgeMode mode) noexcept;
  // Cycles per mode (forward, reverse, brake, coast) in the accounted quantum.
  using ModeCycles = std::array<std::uint64_t, 4>;
  BridgeQuantum FromCycles(const ModeCycles& cycles) const noexcept;

  avr_t* avr_;
  MotorDriverConfig config_;
  std::uint64_t quantum_cycles_;
  ChangeListener listener_ = nullptr;
  void* listener_context_ = nullptr;
  avr_irq_t* ena_irq_ = nullptr;
  avr_irq_t* in1_irq_ = nullptr;
  avr_irq_t* in2_irq_ = nullptr;
  bool ena_ = false, in1_ = false, in2_ = false;
  std::uint64_t ena_rises_ = 0;
  EdgePredictor predictor_;

  // The quantum edges were last seen in.
  std::uint64_t accounted_ = 0;
  bool accounted_changed_ = false;
  plant::BridgeMode start_mode_ = plant::BridgeMode::kCoast;  // at its start
  ModeCycles booked_{};                                       // its time up to mode_since_
  Cycles mode_since_{0};
  // The changed quantum before it.
  bool have_closed_ = false;
  std::uint64_t closed_index_ = 0;
  BridgeQuantum closed_;
};

}  // namespace cosim
