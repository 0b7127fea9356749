#pragma once
// The L298N's logic inputs as the firmware drives them: the PWM high time
// actually seen on ENA over each quantum and the IN1/IN2 levels. It measures
// pin edges, so it is indifferent to how the firmware makes the waveform
// (hardware PWM, bit-banging, digitalWrite).
//
// Quanta are the cycle ranges [k q, (k+1) q). Nothing runs per quantum: the
// driver accounts the edges as they come, tells a listener the first time
// the pins change inside a quantum (the engine's plan assumed they would
// not), and answers for a quantum once it is over.
#include <cstdint>

#include "cosim/avr.h"
#include "cosim/edge_predictor.h"
#include "cosim/scenario.h"

namespace cosim {

struct MotorDriverConfig {
  PinRef ena;
  PinRef in1;
  PinRef in2;
  // false: the ENA wire is cut. The L298's enable input sinks 30-100 uA when
  // high (datasheet I_iH), so an open input settles low: the bridge is off.
  bool ena_connected = true;
};

// What the bridge's inputs did over one quantum.
struct BridgeQuantum {
  double ena_duty = 0.0;  // ENA high time / quantum length, [0, 1]
  bool in1 = false;       // levels at the end of the quantum
  bool in2 = false;
  friend bool operator==(const BridgeQuantum&, const BridgeQuantum&) = default;
};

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
  BridgeQuantum Held() const noexcept { return Uniform(ena_, in1_, in2_); }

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
  // Moves the accounting to the quantum holding `now` and marks it changed.
  void Changing(Cycles now) noexcept;
  BridgeQuantum Measured() const noexcept;  // the accounted quantum, to its end
  BridgeQuantum Uniform(bool ena, bool in1, bool in2) const noexcept;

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
  bool start_ena_ = false, start_in1_ = false, start_in2_ = false;  // levels at its start
  std::uint64_t high_cycles_ = 0;
  Cycles high_since_{0};
  // The changed quantum before it.
  bool have_closed_ = false;
  std::uint64_t closed_index_ = 0;
  BridgeQuantum closed_;
};

}  // namespace cosim
