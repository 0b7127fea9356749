#include "profile_hook.h"

#include <cxxabi.h>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "cosim/atmega2560_vectors.h"
#include "cosim/loop_detection.h"
#include "cosim/vcd_writer.h"

namespace cosim::app {
namespace {

// The avr-gcc vector that fires on a change of `pin`, if any (ATmega2560
// datasheet Table 14-1 and section 15: INT0..3 on PD0..3, INT4..7 on PE4..7,
// PCINT0..7 on PB0..7, PCINT8 on PE0, PCINT9..15 on PJ0..6, PCINT16..23 on PK0..7).
std::optional<int> PinChangeVector(const PinRef& pin) {
  if (pin.port == 'D' && pin.bit <= 3) return 1 + pin.bit;                                // INT0..3
  if (pin.port == 'E' && pin.bit >= 4) return 1 + pin.bit;                                // INT4..7
  if (pin.port == 'B') return 9;                                                          // PCINT0
  if ((pin.port == 'E' && pin.bit == 0) || (pin.port == 'J' && pin.bit <= 6)) return 10;  // PCINT1
  if (pin.port == 'K') return 11;                                                         // PCINT2
  return std::nullopt;
}

// A function by its ELF name, mangled ("_Z14serialEventRunv") or as C++
// spells it ("serialEventRun", "HardwareSerial::write"): the first whose
// demangled name up to its parameter list matches.
std::optional<ElfSymbol> FindFunction(const ElfSymbols& symbols, const std::string& name) {
  if (auto exact = symbols.Find(name); exact && exact->is_function) return exact;
  for (const ElfSymbol& s : symbols.all()) {
    if (!s.is_function) continue;
    int status = 0;
    char* demangled = abi::__cxa_demangle(s.name.c_str(), nullptr, nullptr, &status);
    if (status != 0 || demangled == nullptr) continue;
    std::string text(demangled);
    std::free(demangled);
    if (text == name || text.substr(0, text.find('(')) == name) return s;
  }
  return std::nullopt;
}

// Without symbols (a HEX): the vectors whose table slot jumps somewhere
// other than where most slots go (avr-libc's __bad_interrupt, the default
// handler every unused vector shares).
std::vector<int> HandledVectors(const Avr& avr) {
  const avr_t* mcu = avr.raw();
  std::map<std::uint32_t, int> slots_by_target;
  std::vector<std::optional<std::uint32_t>> targets(kAtmega2560VectorCount);
  for (int v = 1; v < kAtmega2560VectorCount; ++v) {
    const std::uint32_t at = std::uint32_t(v * kAtmega2560VectorSlotBytes);
    if (at + 3 > mcu->flashend) break;
    const std::uint16_t first = std::uint16_t(mcu->flash[at] | (mcu->flash[at + 1] << 8));
    const std::uint16_t second = std::uint16_t(mcu->flash[at + 2] | (mcu->flash[at + 3] << 8));
    if ((first & 0xFE0E) != 0x940C) continue;  // not a JMP
    const std::uint32_t target = (std::uint32_t((first >> 3) & 0x3E) | (first & 1)) << 16 | second;
    targets[std::size_t(v)] = target;
    ++slots_by_target[target];
  }
  std::uint32_t shared = 0;
  int most = 0;
  for (const auto& [target, count] : slots_by_target) {
    if (count > most) most = count, shared = target;
  }
  std::vector<int> handled;
  for (int v = 1; v < kAtmega2560VectorCount; ++v) {
    if (targets[std::size_t(v)] && (most < 2 || *targets[std::size_t(v)] != shared)) handled.push_back(v);
  }
  return handled;
}

}  // namespace

ProfileHook::ProfileHook(Engine& engine, const std::string& loop_symbol)
    : engine_(engine),
      profiler_(engine.avr(), &engine.symbols()),
      trig_(engine.avr(), engine.scenario().wiring.sonar_trig.port, engine.scenario().wiring.sonar_trig.bit) {
  vcd_ids_.fill(-1);
  const std::string firmware = engine.scenario().firmware.string();
  const bool hex = engine.symbols().all().empty();
  if (hex && !loop_symbol.empty()) {
    throw std::invalid_argument("--profile-loop " + loop_symbol +
                                " needs the firmware as an ELF (names are ELF "
                                "symbols), got a HEX: " +
                                firmware +
                                " (without --profile-loop the loop is found "
                                "from the timer ISRs or the TRIG pin)");
  }
  if (loop_symbol.empty()) {
    calls_.emplace(engine.avr(), engine.symbols(), std::nullopt, true);
  } else {
    if (const auto function = FindFunction(engine.symbols(), loop_symbol)) {
      calls_.emplace(engine.avr(), engine.symbols(), function->address, false);
      loop_function_ = loop_symbol;
    } else if (const auto data = engine.symbols().Find(loop_symbol); data && !data->is_function) {
      changes_.emplace(engine.avr(), ResolveIntegerVariable(engine.symbols(), loop_symbol));
    } else {
      throw std::invalid_argument("--profile-loop: the firmware has no function or variable '" + loop_symbol + "' (" +
                                  firmware + ")");
    }
  }
  // The counter the engine checks, with the same size rules (counter_check.h).
  const EncoderCounterVariable counter =
      ResolveEncoderCounter(engine.symbols(), engine.scenario().recording.encoder_counter_symbol,
                            engine.scenario().recording.encoder_counter);
  if (counter.variable) {
    counter_ = *counter.variable;
    counter_wrap_bits_ = counter.wrap_bits;
    counter_at_reset_ = engine.avr().ReadInteger(*counter_).value_or(0);
  }
  profiler_.SetObserver(this);
}

ProfileHook::~ProfileHook() {
  for (avr_irq_t* irq : encoder_pins_) avr_irq_unregister_notify(irq, &ProfileHook::OnEncoderPin, this);
}

void ProfileHook::OnAttach(Engine& engine) {
  // After the encoder part has put its power-on phase on the pins: from
  // here on every count change is an edge.
  if (!counter_) return;
  const Wiring& w = engine.scenario().wiring;
  std::vector<int> vectors;
  for (const PinRef& pin : {w.encoder_a, w.encoder_b}) {
    if (auto v = PinChangeVector(pin)) vectors.push_back(*v);
  }
  last_count_ = engine.encoder().count_sent();
  // In the firmware's convention, and not before it first writes its counter:
  // edges sent while its C runtime or setup() runs are not lost edges.
  integrity_.emplace(engine.avr(), *counter_, profiler_, vectors, engine.scenario().recording.encoder_counter,
                     last_count_, counter_at_reset_, counter_wrap_bits_);
  for (const PinRef& pin : {w.encoder_a, w.encoder_b}) {
    encoder_pins_.push_back(engine.avr().PinIrq(pin.port, pin.bit));
    avr_irq_register_notify(encoder_pins_.back(), &ProfileHook::OnEncoderPin, this);
  }
}

void ProfileHook::OnYield(Engine&, Cycles now) {
  if (integrity_) integrity_->Check(now);
}

void ProfileHook::OnMcuReset(Engine&, Cycles) {
  if (calls_) calls_->RearmAfterReset();
  if (changes_) changes_->RearmAfterReset();
}

void ProfileHook::OnVcdOpen(Engine& engine, VcdWriter& vcd) {
  // One wire per vector the firmware handles: its ELF has __vector_N.
  const std::vector<int> from_table =
      engine.symbols().all().empty() ? HandledVectors(engine.avr()) : std::vector<int>{};  // a HEX: its jump table
  for (int v = 1; v < kAtmega2560VectorCount; ++v) {
    const bool handled = engine.symbols().all().empty()
                             ? std::find(from_table.begin(), from_table.end(), v) != from_table.end()
                             : engine.symbols().Find(AvrGccVectorSymbol(v)).has_value();
    if (!handled) continue;
    vcd_ids_[std::size_t(v)] = vcd.AddWire("isr_" + std::string(Atmega2560VectorName(v)));
  }
  vcd_ = &vcd;
}

void ProfileHook::OnFinish(Engine& engine, RunResult&) {
  if (integrity_) integrity_->Check(Cycles{engine.avr().raw()->cycle});
  report_.profile = profiler_.Snapshot();
  if (changes_) {
    report_.loop = changes_->Summary();
    report_.loop->how_found = "named with --profile-loop (a variable)";
  } else if (!loop_function_.empty()) {
    LoopTiming& loop = report_.loop.emplace();
    loop.source = "entries into " + loop_function_;
    loop.how_found = "named with --profile-loop";
    loop.edges = calls_->timed_entries();
    loop.period = calls_->TimedPeriod();
    loop.jitter_cycles = loop.period.count ? loop.period.max_cycles - loop.period.min_cycles : 0;
    loop.execution = calls_->TimedExecution();
  } else {
    report_.loop = DetectLoop();
  }
  if (integrity_) report_.encoder = integrity_->report();
  profiler_.SetObserver(nullptr);
  vcd_ = nullptr;  // the engine commits it next
}

// The encoder part steps its count before it drives the pin, and this hook
// (registered after the port's own, so called before it) runs before the
// MCU sees the level: the moment to tell the checker an edge is coming.
void ProfileHook::OnEncoderPin(avr_irq_t*, std::uint32_t, void* param) noexcept {
  auto& self = *static_cast<ProfileHook*>(param);
  const std::int64_t count = self.engine_.encoder().count_sent();
  if (count == self.last_count_) return;  // not an edge (a stuck channel released, ...)
  self.last_count_ = count;
  self.integrity_->BeforeEdge(Cycles{self.engine_.avr().raw()->cycle}, count);
}

int ProfileHook::VcdId(int vector) const noexcept {
  return vector >= 0 && std::size_t(vector) < vcd_ids_.size() ? vcd_ids_[std::size_t(vector)] : -1;
}

// High from the handler's first instruction to the end of RETI: the
// "duration" the table reports. Both are the current cycle when called.
void ProfileHook::OnIsrEntered(const IsrEvent& e) noexcept {
  if (e.vector >= 0 && std::size_t(e.vector) < handler_starts_.size()) {
    HandlerStarts& h = handler_starts_[std::size_t(e.vector)];
    if (h.seen) h.periods.Add((e.handler_start - h.last).count);
    h.seen = true;
    h.last = e.handler_start;
  }
  if (vcd_ && VcdId(e.vector) >= 0) vcd_->Change(e.handler_start, VcdId(e.vector), 1);
}

void ProfileHook::OnIsrReturned(const IsrEvent& e) noexcept {
  if (vcd_ && VcdId(e.vector) >= 0) vcd_->Change(e.reti_end, VcdId(e.vector), 0);
}

}  // namespace cosim::app

namespace cosim::app {

namespace {

// The loop's timing once the rule chose a timer ISR or a function: its
// execution from the call tracker.
void FillChosenLoop(const LoopCandidate& c, const std::vector<const FunctionCalls*>& calls, LoopTiming& loop) {
  if (c.kind == LoopCandidate::Kind::kTimerIsr) {
    loop.source = c.name + " ISR" + (c.detail.empty() ? "" : ", " + c.detail);
    for (const FunctionCalls* fc : calls) {
      if (!fc->main_line && !c.detail.empty() && fc->function == c.detail) loop.execution = CallTracker::Execution(*fc);
    }
  } else {
    loop.source = "entries into " + c.name + ", " + c.detail;
    for (const FunctionCalls* fc : calls) {
      if (fc->main_line && fc->function == c.name && "called from " + fc->called_from == c.detail) {
        loop.execution = CallTracker::Execution(*fc);
      }
    }
  }
  loop.edges = c.entries;
  loop.period = c.period;
  loop.jitter_cycles = c.period.count ? c.period.max_cycles - c.period.min_cycles : 0;
}

// Main-line functions by call site as loop candidates.
std::vector<LoopCandidate> FunctionCandidates(const std::vector<const FunctionCalls*>& calls, std::uint64_t slack) {
  std::vector<LoopCandidate> functions;
  for (const FunctionCalls* fc : calls) {
    if (!fc->main_line) continue;
    LoopCandidate c;
    c.kind = LoopCandidate::Kind::kFunction;
    c.name = fc->function;
    c.detail = "called from " + fc->called_from;
    c.entries = fc->entries;
    c.depth = fc->depth;
    c.work_cycles = fc->execution.Summary().mean_cycles;
    Shape(fc->periods, kFunctionPeriodTolerance, slack, c);
    functions.push_back(std::move(c));
  }
  return functions;
}

}  // namespace

// The timer ISRs as loop candidates (the Arduino core's millis() tick excluded).
std::vector<LoopCandidate> ProfileHook::IsrCandidates() const {
  const bool arduino_millis = engine_.symbols().Find("timer0_millis").has_value();
  std::vector<LoopCandidate> isrs;
  for (const VectorTiming& v : report_.profile.vectors) {
    if (v.name.rfind("TIMER", 0) != 0 || std::size_t(v.vector) >= handler_starts_.size()) continue;
    LoopCandidate c;
    c.kind = LoopCandidate::Kind::kTimerIsr;
    c.name = v.name;
    c.detail = v.handler;
    c.entries = v.duration.count;
    c.work_cycles = v.duration.mean_cycles;
    Shape(handler_starts_[std::size_t(v.vector)].periods, kIsrPeriodTolerance, 0, c);
    if (v.name == "TIMER0_OVF" && arduino_millis) c.excluded = "the Arduino core's millis() tick";
    isrs.push_back(std::move(c));
  }
  return isrs;
}

// The candidates for loop_detection.h's rule, from what the run recorded.
LoopTiming ProfileHook::DetectLoop() const {
  const std::uint32_t f = engine_.avr().f_cpu_hz();
  const std::vector<const FunctionCalls*> calls = calls_->MainLineCalls();
  const auto slack = static_cast<std::uint64_t>(kMillisTickSlack_s * f);
  LoopCandidate pin;
  pin.kind = LoopCandidate::Kind::kPin;
  const LoopTiming trig = trig_.Summary();
  pin.name = std::string("P") + trig.port + std::to_string(trig.bit);
  pin.detail = "the sonar TRIG pin, rising edges";
  pin.entries = trig.edges;
  Shape(trig_.periods(), kFunctionPeriodTolerance, slack, pin);

  const LoopDetection d = DetectControlLoop(IsrCandidates(), FunctionCandidates(calls, slack), pin, f);
  LoopTiming loop;
  if (d.chosen && d.chosen->kind == LoopCandidate::Kind::kPin) {
    loop = trig;
  } else if (d.chosen) {
    FillChosenLoop(*d.chosen, calls, loop);
  } else {
    loop.found = false;
    loop.source = "none";
  }
  loop.how_found = d.reason;
  loop.considered = d.considered;
  return loop;
}

}  // namespace cosim::app
