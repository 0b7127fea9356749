#include "cosim/isr_report.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "cosim/atmega2560_vectors.h"
#include "cosim/atomic_file.h"
#include "cosim/input_error.h"

namespace cosim {

namespace {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

double Us(double cycles, std::uint32_t f_cpu_hz) { return cycles * 1e6 / double(f_cpu_hz); }

std::string Where(const IrqOffStretch& s, const ElfSymbols* symbols) {
  switch (s.cause) {
    case IrqOffStretch::Cause::kNone:
      return "none seen";
    case IrqOffStretch::Cause::kIsrEntry: {
      const auto name = Atmega2560VectorNameOrNumber(s.vector);
      return "in ISR " + name;
    }
    case IrqOffStretch::Cause::kReset:
      return "after reset";
    case IrqOffStretch::Cause::kInstruction:
      break;
  }
  const std::string at = symbols ? symbols->Describe(s.pc) : Format("0x%05x", s.pc);
  return "cleared at " + at;
}

std::string CauseName(IrqOffStretch::Cause cause) {
  switch (cause) {
    case IrqOffStretch::Cause::kNone:
      return "none";
    case IrqOffStretch::Cause::kInstruction:
      return "instruction";
    case IrqOffStretch::Cause::kIsrEntry:
      return "isr_entry";
    case IrqOffStretch::Cause::kReset:
      return "reset";
  }
  return "none";
}

// --- a minimal JSON writer: objects, arrays, numbers, strings -------------
class Json {
 public:
  std::string str() && { return std::move(out_); }
  Json& Open(const char* key, char bracket) {
    Key(key);
    out_ += bracket;
    first_ = true;
    return *this;
  }
  Json& Close(char bracket) {
    out_ += bracket;
    first_ = false;
    return *this;
  }
  Json& Num(const char* key, double v) {
    Key(key);
    if (!std::isfinite(v)) {
      out_ += "null";
    } else {
      out_ += Format("%.10g", v);
    }
    return *this;
  }
  Json& Int(const char* key, std::int64_t v) {
    Key(key);
    out_ += std::to_string(v);
    return *this;
  }
  Json& UInt(const char* key, std::uint64_t v) {
    Key(key);
    out_ += std::to_string(v);
    return *this;
  }
  Json& Bool(const char* key, bool v) {
    Key(key);
    out_ += v ? "true" : "false";
    return *this;
  }
  Json& Null(const char* key) {
    Key(key);
    out_ += "null";
    return *this;
  }
  Json& Str(const char* key, const std::string& v) {
    Key(key);
    out_ += '"';
    for (const char c : v) {
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        out_ += Format("\\u%04x", c);
      } else {
        out_ += c;
      }
    }
    out_ += '"';
    return *this;
  }

 private:
  void Key(const char* key) {
    if (!first_) out_ += ',';
    first_ = false;
    if (key) {
      out_ += '"';
      out_ += key;
      out_ += "\":";
    }
  }
  std::string out_;
  bool first_ = true;
};

void StatsJson(Json& j, const char* key, const CycleStats& s, std::uint32_t f) {
  j.Open(key, '{')
      .UInt("count", s.count)
      .UInt("min_cycles", s.min_cycles)
      .Num("mean_cycles", s.mean_cycles)
      .UInt("p99_cycles", s.p99_cycles)
      .UInt("max_cycles", s.max_cycles)
      .Num("stddev_cycles", s.stddev_cycles)
      .Num("min_us", Us(double(s.min_cycles), f))
      .Num("mean_us", Us(s.mean_cycles, f))
      .Num("p99_us", Us(double(s.p99_cycles), f))
      .Num("max_us", Us(double(s.max_cycles), f))
      .Close('}');
}

void StretchJson(Json& j, const char* key, const IrqOffStretch& s, std::uint32_t f, const ElfSymbols* symbols) {
  j.Open(key, '{')
      .Str("cause", CauseName(s.cause))
      .UInt("start_cycle", s.start.count)
      .UInt("length_cycles", s.length_cycles)
      .Num("length_us", Us(double(s.length_cycles), f));
  if (s.cause == IrqOffStretch::Cause::kIsrEntry) j.Str("vector", Atmega2560VectorNameOrNumber(s.vector));
  if (s.cause == IrqOffStretch::Cause::kInstruction) {
    j.UInt("pc", s.pc);
    if (symbols) j.Str("where", symbols->Describe(s.pc));
  }
  j.Close('}');
}

std::string StatsLine(const char* label, const CycleStats& s, std::uint32_t f) {
  return Format("  %s: min %llu / mean %.1f / p99 %llu / max %llu cycles = %.2f / %.2f / %.2f / %.2f us\n", label,
                static_cast<unsigned long long>(s.min_cycles), s.mean_cycles,
                static_cast<unsigned long long>(s.p99_cycles), static_cast<unsigned long long>(s.max_cycles),
                Us(double(s.min_cycles), f), Us(s.mean_cycles, f), Us(double(s.p99_cycles), f),
                Us(double(s.max_cycles), f));
}

std::string FormatLoop(const LoopTiming& l, std::uint32_t f) {
  std::string out;
  if (!l.found) {
    out += "control loop: " + l.how_found + "\n";
    for (const std::string& c : l.considered) out += "  closest: " + c + "\n";
    return out;
  }
  const std::string source = l.source.empty() ? Format("P%c%d rising edges", l.port, l.bit) : l.source;
  out += Format("control loop (%s): %llu periods, mean %.1f cycles (%.2f us, %.2f Hz)\n", source.c_str(),
                static_cast<unsigned long long>(l.period.count), l.period.mean_cycles, Us(l.period.mean_cycles, f),
                l.period.mean_cycles > 0 ? f / l.period.mean_cycles : 0.0);
  out +=
      Format("  min %llu / p99 %llu / max %llu cycles; jitter %llu cycles (%.2f us) peak to peak, %.2f us rms\n",
             static_cast<unsigned long long>(l.period.min_cycles), static_cast<unsigned long long>(l.period.p99_cycles),
             static_cast<unsigned long long>(l.period.max_cycles), static_cast<unsigned long long>(l.jitter_cycles),
             Us(double(l.jitter_cycles), f), Us(l.period.stddev_cycles, f));
  if (!l.how_found.empty()) out += "  why this source: " + l.how_found + "\n";
  if (l.execution) {
    const ExecutionTiming& e = *l.execution;
    out += Format("  execution, entry -> return, over %llu calls (ISRs that interrupt it included):\n",
                  static_cast<unsigned long long>(e.with_isrs.count));
    out += StatsLine("with ISRs   ", e.with_isrs, f);
    out += StatsLine("without ISRs", e.without_isrs, f);
    out += Format(
        "  %llu calls interrupted by an ISR, %llu recursive entries (inside the outer call's time), %llu unfinished\n",
        static_cast<unsigned long long>(e.interrupted_calls), static_cast<unsigned long long>(e.recursive_entries),
        static_cast<unsigned long long>(e.unfinished));
  }
  for (const std::string& c : l.considered) out += "  also periodic: " + c + "\n";
  return out;
}

}  // namespace

namespace {

// One vector's two rows: cycles, then microseconds.
std::string FormatVectorRows(const VectorTiming& v, std::uint32_t f, double window) {
  std::string out;
  const double share = window > 0 ? 100.0 * double(v.self_cycles) / window : 0.0;
  out += Format(
      "%-13s %-11s %8llu | %6llu %7.1f %6llu %6llu %s | %6llu %7.1f %6llu %6llu %s | %6.2f %5llu\n", v.name.c_str(),
      v.handler.empty() ? "-" : v.handler.c_str(), static_cast<unsigned long long>(v.duration.count),
      static_cast<unsigned long long>(v.latency.min_cycles), v.latency.mean_cycles,
      static_cast<unsigned long long>(v.latency.p99_cycles), static_cast<unsigned long long>(v.latency.max_cycles),
      "cy", static_cast<unsigned long long>(v.duration.min_cycles), v.duration.mean_cycles,
      static_cast<unsigned long long>(v.duration.p99_cycles), static_cast<unsigned long long>(v.duration.max_cycles),
      "cy", share, static_cast<unsigned long long>(v.nested_count));
  out += Format("%-13s %-11s %8s | %6.2f %7.2f %6.2f %6.2f %s | %6.2f %7.2f %6.2f %6.2f %s |\n", "", "", "",
                Us(double(v.latency.min_cycles), f), Us(v.latency.mean_cycles, f), Us(double(v.latency.p99_cycles), f),
                Us(double(v.latency.max_cycles), f), "us", Us(double(v.duration.min_cycles), f),
                Us(v.duration.mean_cycles, f), Us(double(v.duration.p99_cycles), f),
                Us(double(v.duration.max_cycles), f), "us");
  return out;
}

std::string FormatEncoder(const EncoderIntegrityReport& e, std::uint32_t f) {
  std::string out;
  const std::string expected = e.expected_count == e.expected_count_max
                                   ? std::to_string(e.expected_count)
                                   : std::to_string(e.expected_count) + ".." + std::to_string(e.expected_count_max);
  out +=
      Format("encoder: %llu edges sent, expected count %s, firmware %lld%s; %s",
             static_cast<unsigned long long>(e.edges_sent), expected.c_str(), static_cast<long long>(e.firmware_count),
             e.last_check_settled ? "" : " (read with an edge still being counted)", e.convention.c_str());
  if (!e.counter_written) {
    out += ": the counter never changed from its value at reset: not checked\n";
  } else if (e.convention_mismatch) {
    out += " (not lost edges)\n";
  } else if (!e.miscounted) {
    out += Format(": exact at all %llu settled checks\n", static_cast<unsigned long long>(e.settled_checks));
  } else {
    out += Format(
        "\n  first lost edge: #%llu at %.6f s, edge rate then %.0f edges/s (interval %llu cycles); error at last "
        "check %lld\n",
        static_cast<unsigned long long>(e.first_lost_edge_index), double(e.first_lost_edge.count) / f,
        e.edge_rate_at_loss_hz, static_cast<unsigned long long>(e.interval_at_loss_cycles),
        static_cast<long long>(e.count_error));
  }
  return out;
}

}  // namespace

std::string FormatIsrReportTable(const IsrReport& report, const ElfSymbols* symbols) {
  const IsrProfile& p = report.profile;
  const std::uint32_t f = p.f_cpu_hz;
  const double window = double(p.window_cycles());
  std::string out;
  out += Format("ISR profile over %.6f s simulated (%llu cycles at %.0f MHz)\n", window / f,
                static_cast<unsigned long long>(p.window_cycles()), f / 1e6);
  out += Format("%-13s %-11s %8s | %-31s | %-31s | %6s %5s\n", "", "", "", "latency: raised -> 1st instr.",
                "duration: 1st instr. -> RETI end", "", "");
  out += Format("%-13s %-11s %8s | %6s %7s %6s %6s %s | %6s %7s %6s %6s %s | %6s %5s\n", "vector", "handler", "count",
                "min", "mean", "p99", "max", "", "min", "mean", "p99", "max", "", "CPU %", "nest");
  for (const VectorTiming& v : p.vectors) out += FormatVectorRows(v, f, window);
  if (p.vectors.empty()) out += "(no interrupt was raised)\n";
  out += Format("time in ISRs: %.3f%% of the CPU (%llu cycles); deepest nesting %d\n", 100.0 * p.isr_share(),
                static_cast<unsigned long long>(p.isr_cycles), p.max_depth);
  out += Format("longest with interrupts disabled: %llu cycles (%.2f us), %s\n",
                static_cast<unsigned long long>(p.longest_irq_off.length_cycles),
                Us(double(p.longest_irq_off.length_cycles), f), Where(p.longest_irq_off, symbols).c_str());
  out += Format("  outside ISRs (CLI/SREG writes): %llu cycles (%.2f us), %s\n",
                static_cast<unsigned long long>(p.longest_irq_off_outside_isr.length_cycles),
                Us(double(p.longest_irq_off_outside_isr.length_cycles), f),
                Where(p.longest_irq_off_outside_isr, symbols).c_str());
  out += Format("  total %.3f%% of the time; reset to first SEI: %llu cycles\n",
                window > 0 ? 100.0 * double(p.irq_off_cycles) / window : 0.0,
                static_cast<unsigned long long>(p.boot_irq_off_cycles));
  if (report.loop) out += FormatLoop(*report.loop, f);
  if (report.encoder) out += FormatEncoder(*report.encoder, f);
  return out;
}

namespace {

void VectorsJson(Json& j, const IsrProfile& p, std::uint32_t f, double window) {
  j.Open("vectors", '[');
  for (const VectorTiming& v : p.vectors) {
    j.Open(nullptr, '{').Int("vector", v.vector).Str("name", v.name);
    if (v.handler.empty()) {
      j.Null("handler");
    } else {
      j.Str("handler", v.handler);
    }
    j.UInt("raised", v.raised_count).UInt("count", v.duration.count);
    StatsJson(j, "latency", v.latency, f);
    StatsJson(j, "duration", v.duration, f);
    j.UInt("self_cycles", v.self_cycles)
        .Num("cpu_share", window > 0 ? double(v.self_cycles) / window : 0.0)
        .UInt("nested", v.nested_count)
        .UInt("preempted_by_other", v.preempting_count)
        .Close('}');
  }
  j.Close(']');
}

void LoopJson(Json& j, const LoopTiming& l, std::uint32_t f) {
  j.Open("loop", '{');
  if (l.source.empty()) {
    j.Str("pin", Format("P%c%d", l.port, l.bit));
  } else {
    j.Str("source", l.source);
  }
  j.Bool("found", l.found).Str("how_found", l.how_found);
  j.UInt("edges", l.edges);
  StatsJson(j, "period", l.period, f);
  j.UInt("jitter_cycles", l.jitter_cycles).Num("jitter_us", Us(double(l.jitter_cycles), f));
  if (l.execution) {
    const ExecutionTiming& e = *l.execution;
    j.Open("execution", '{').Bool("isrs_inside_included", true);
    StatsJson(j, "with_isrs", e.with_isrs, f);
    StatsJson(j, "without_isrs", e.without_isrs, f);
    j.UInt("interrupted_calls", e.interrupted_calls)
        .UInt("recursive_entries", e.recursive_entries)
        .UInt("unfinished", e.unfinished)
        .Close('}');
  } else {
    j.Null("execution");
  }
  j.Open("considered", '[');
  for (const std::string& c : l.considered) j.Str(nullptr, c);
  j.Close(']').Close('}');
}

void EncoderJson(Json& j, const EncoderIntegrityReport& e, std::uint32_t f) {
  j.Open("encoder", '{')
      .UInt("edges_sent", e.edges_sent)
      .Int("expected_count", e.expected_count)
      .Int("expected_count_max", e.expected_count_max)
      .Bool("counter_written", e.counter_written)
      .Bool("convention_mismatch", e.convention_mismatch)
      .Str("convention", e.convention)
      .Int("firmware_count", e.firmware_count)
      .Bool("last_check_settled", e.last_check_settled)
      .Int("count_error", e.count_error)
      .UInt("settled_checks", e.settled_checks)
      .Bool("miscounted", e.miscounted);
  if (e.miscounted) {
    j.UInt("first_lost_edge_index", e.first_lost_edge_index)
        .UInt("first_lost_edge_cycle", e.first_lost_edge.count)
        .Num("first_lost_edge_s", double(e.first_lost_edge.count) / f)
        .UInt("interval_at_loss_cycles", e.interval_at_loss_cycles)
        .Num("edge_rate_at_loss_hz", e.edge_rate_at_loss_hz)
        .UInt("detected_at_cycle", e.detected_at.count);
  }
  j.Close('}');
}

}  // namespace

std::string IsrReportJson(const IsrReport& report, const ElfSymbols* symbols) {
  const IsrProfile& p = report.profile;
  const std::uint32_t f = p.f_cpu_hz;
  const double window = double(p.window_cycles());
  Json j;
  j.Open(nullptr, '{').UInt("f_cpu_hz", f);
  j.Open("window", '{')
      .UInt("start_cycle", p.window_start.count)
      .UInt("end_cycle", p.window_end.count)
      .UInt("cycles", p.window_cycles())
      .Num("seconds", window / f)
      .Close('}');
  VectorsJson(j, p, f, window);
  j.UInt("isr_cycles", p.isr_cycles).Num("isr_cpu_share", p.isr_share()).Int("max_nesting_depth", p.max_depth);
  j.Open("irq_off", '{')
      .UInt("total_cycles", p.irq_off_cycles)
      .Num("share", window > 0 ? double(p.irq_off_cycles) / window : 0.0)
      .UInt("boot_cycles", p.boot_irq_off_cycles);
  StretchJson(j, "longest", p.longest_irq_off, f, symbols);
  StretchJson(j, "longest_outside_isr", p.longest_irq_off_outside_isr, f, symbols);
  j.Close('}');
  if (report.loop) {
    LoopJson(j, *report.loop, f);
  } else {
    j.Null("loop");
  }
  if (report.encoder) {
    EncoderJson(j, *report.encoder, f);
  } else {
    j.Null("encoder");
  }
  j.Close('}');
  return std::move(j).str() + "\n";
}

void WriteIsrReportJson(const std::filesystem::path& path, const IsrReport& report, const ElfSymbols* symbols) {
  const std::string text = IsrReportJson(report, symbols);
  AtomicFile file(path);  // no temporary file stays behind, even when the rename fails
  file.Write(text.data(), text.size());
  file.Commit();
}

}  // namespace cosim
