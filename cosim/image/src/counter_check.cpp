#include "cosim/counter_check.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace cosim {
namespace {

std::int64_t FloorDiv(std::int64_t a, std::int64_t b) noexcept {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

std::string Seconds(Cycles c, double f_cpu_hz) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", double(c.count) / f_cpu_hz);
  return text;
}

std::string Range(std::int64_t lo, std::int64_t hi) {
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
}

std::string Signed(int sign) { return sign > 0 ? "+1" : "-1"; }

// The signed type a counter of this many bytes is read as; null for a size no integer has.
const char* IntegerTypeOfSize(std::uint32_t bytes) {
  switch (bytes) {
    case 1:
      return "i8";
    case 2:
      return "i16";
    case 4:
      return "i32";
    case 8:
      return "i64";
    default:
      return nullptr;
  }
}

}  // namespace

EncoderCounterVariable ResolveEncoderCounter(const ElfSymbols& symbols, const std::string& spec,
                                             const EncoderCounterConvention& declared) {
  EncoderCounterVariable out;
  const std::string name = spec.substr(0, spec.find(':'));
  if (name.empty()) return out;
  std::optional<ElfSymbol> symbol;
  try {
    symbol = symbols.Find(name);
  } catch (const std::exception& e) {  // a plain name that fits several symbols
    out.unusable = std::string("encoder counter: ") + e.what();
    return out;
  }
  if (!symbol || symbol->is_function) return out;
  const bool typed = spec.find(':') != std::string::npos;
  FirmwareVariable variable;
  if (typed) variable = ResolveFirmwareVariable(symbols, spec);  // a bad type is the user's to fix
  std::uint32_t bytes = symbol->size_bytes;
  if (!typed) {
    const char* type = IntegerTypeOfSize(bytes);
    if (type == nullptr) {
      out.unusable =
          "encoder counter `" + name + "` is " + std::to_string(bytes) + " bytes in the ELF: not an integer counter";
      return out;
    }
    variable = ResolveFirmwareVariable(symbols, name + ":" + type);
  } else {
    const std::string type = spec.substr(spec.find(':') + 1);
    if (type == "f32") {
      out.unusable = "encoder counter `" + spec + "`: a counter is an integer, not f32";
      return out;
    }
    bytes = type == "i8" || type == "u8"     ? 1
            : type == "i16" || type == "u16" ? 2
            : type == "i64" || type == "u64" ? 8
                                             : 4;
  }
  if (declared.bytes && std::uint32_t(*declared.bytes) != bytes) {
    out.unusable = "encoder counter `" + name + "`: declared bytes: " + std::to_string(*declared.bytes) +
                   ", but it is " + std::to_string(bytes) + " bytes" + (typed ? " by its type" : " in the ELF");
    return out;
  }
  if (bytes < 4 && !declared.bytes && !typed) {
    out.unusable = "encoder counter `" + name + "` is a " + std::to_string(bytes) + "-byte variable (it wraps at " +
                   (bytes == 1 ? "128" : "32768") + " counts): declare it, e.g. encoder_counter: {symbol: " + name +
                   ", bytes: " + std::to_string(bytes) + "}";
    return out;
  }
  out.variable = variable;
  out.wrap_bits = bytes < 4 ? int(8 * bytes) : 0;
  return out;
}

namespace {

// Steps k -> k+1 (k mod 4 == r) among the counts [from, to), from <= to.
std::int64_t StepsAt(std::int64_t from, std::int64_t to, int r) noexcept {
  return FloorDiv(to - 1 - r, 4) - FloorDiv(from - 1 - r, 4);
}

std::int64_t StepsIn(std::int64_t from, std::int64_t to, std::uint8_t set) noexcept {
  std::int64_t n = 0;
  for (int r = 0; r < 4; ++r) {
    if (set & (1u << r)) n += StepsAt(from, to, r);
  }
  return n;
}

}  // namespace

// Steps k -> k+1 by k mod 4, with the phases 0 -> B -> AB -> A (quadrature_encoder.h):
// step 0 raises B, 1 raises A, 2 drops B, 3 drops A.
CounterCheck::CounterCheck(const EncoderCounterConvention& declared, std::int64_t power_on_count_x4,
                           std::int64_t value_at_reset, int wrap_bits, EncoderCheck& out)
    : wrap_bits_(wrap_bits), out_(out), position_(power_on_count_x4) {
  out_.available = true;
  out_.value_at_reset = value_at_reset;
  out_.scale_declared = declared.scale.has_value();
  out_.sign_declared = declared.sign.has_value();
  out_.offset_declared = declared.offset.has_value();
  declared_offset_ = declared.offset;
  struct Kind {
    int scale;
    std::uint8_t up, down;
  };
  constexpr Kind kKinds[] = {
      {4, 0xf, 0xf},                                               // every edge
      {2, 0xa, 0xa}, {2, 0x5, 0x5},                                // both edges of A; of B
      {1, 0x1, 0x1}, {1, 0x2, 0x2}, {1, 0x4, 0x4}, {1, 0x8, 0x8},  // one edge, both ways
      {1, 0x2, 0x8}, {1, 0x8, 0x2}, {1, 0x1, 0x4}, {1, 0x4, 0x1},  // A rising, A falling, B rising, B falling
  };
  for (int sign : {+1, -1}) {
    for (const Kind& k : kKinds) {
      if (declared.scale && *declared.scale != k.scale) continue;
      if (declared.sign && *declared.sign != sign) continue;
      Candidate c;
      c.scale = k.scale;
      c.sign = sign;
      c.up = k.up;
      c.down = k.down;
      if (declared.offset) {
        c.have_offset = true;
        c.offset = *declared.offset;
      }
      candidates_.push_back(c);
    }
  }
  out_.candidates_left = int(candidates_.size());
  if (declared.offset) {
    min_count_ = max_count_ = power_on_count_x4;
    have_count_range_ = true;
  }
  Publish();
}

void CounterCheck::Moved(std::int64_t count_x4) noexcept {
  if (count_x4 == position_) return;
  for (Candidate& c : candidates_) {
    c.decoded += count_x4 > position_ ? StepsIn(position_, count_x4, c.up) : -StepsIn(count_x4, position_, c.down);
  }
  position_ = count_x4;
}

// A 1- or 2-byte counter wraps: follow it by its steps, which are far
// smaller than half its range between two readings.
std::int64_t CounterCheck::Unwrap(std::int64_t raw) noexcept {
  const std::int64_t turn = std::int64_t(1) << (wrap_bits_ > 0 ? wrap_bits_ : 1);
  if (!have_previous_) {
    have_previous_ = true;
    previous_raw_ = raw;
    unwrapped_ = raw;
    if (wrap_bits_ > 0 && declared_offset_) {
      // The turn of the counter nearest to the declared zero.
      unwrapped_ = raw + turn * FloorDiv(*declared_offset_ - raw + turn / 2, turn);
    }
    return unwrapped_;
  }
  std::int64_t step = raw - previous_raw_;
  previous_raw_ = raw;
  if (wrap_bits_ > 0) {
    step = ((step % turn) + turn) % turn;
    if (step >= turn / 2) step -= turn;
  }
  unwrapped_ += step;
  return unwrapped_;
}

bool CounterCheck::SameConvention() const noexcept {
  int scale = 0, sign = 0;
  for (const Candidate& c : candidates_) {
    if (!c.alive) continue;
    if (scale == 0) {
      scale = c.scale;
      sign = c.sign;
    } else if (c.scale != scale || c.sign != sign) {
      return false;
    }
  }
  return scale != 0;
}

void CounterCheck::Publish() noexcept {
  int alive = 0;
  bool have = false;
  for (const Candidate& c : candidates_) {
    if (!c.alive) continue;
    ++alive;
    if (!c.have_offset) continue;
    out_.offset_min = have ? std::min(out_.offset_min, c.offset) : c.offset;
    out_.offset_max = have ? std::max(out_.offset_max, c.offset) : c.offset;
    have = true;
  }
  out_.candidates_left = alive;
  if (SameConvention() && have) {
    for (const Candidate& c : candidates_) {
      if (!c.alive) continue;
      out_.scale = c.scale;
      out_.sign = c.sign;
      break;
    }
  } else if (!determined_) {
    out_.scale = 0;
    out_.sign = 0;
  }
}

CounterCheck::Reading CounterCheck::Observe(Cycles now, std::int64_t firmware, std::int64_t count_sent_x4,
                                            bool settled) noexcept {
  Moved(count_sent_x4);
  if (!out_.first_written) {
    if (firmware == out_.value_at_reset) {
      if (settled) ++out_.samples_before_sync;
      return Reading::kNotChecked;
    }
    out_.first_written = now;
    first_count_ = written_lo_x4_ = written_hi_x4_ = count_sent_x4;
    have_first_count_ = true;
  } else if (firmware != previous_raw_) {
    ++out_.changes_after_written;
  }
  if (have_first_count_) {
    written_lo_x4_ = std::min({written_lo_x4_, count_sent_x4, first_count_});
    written_hi_x4_ = std::max({written_hi_x4_, count_sent_x4, first_count_});
    out_.count_range_after_written_x4 = written_hi_x4_ - written_lo_x4_;
  }
  const std::int64_t value = Unwrap(firmware);
  if (!settled) return Reading::kNotChecked;
  if (!out_.synchronised) {
    out_.synchronised = now;
    out_.fit_first_sent = count_sent_x4;
    out_.fit_first_firmware = value;
  }
  ++out_.samples_checked;
  if (out_.convention_mismatch) return Reading::kConventionMismatch;
  min_count_ = have_count_range_ ? std::min(min_count_, count_sent_x4) : count_sent_x4;
  max_count_ = have_count_range_ ? std::max(max_count_, count_sent_x4) : count_sent_x4;
  have_count_range_ = true;
  return Fit(now, value, count_sent_x4);
}

// A settled sample against the surviving conventions.
CounterCheck::Reading CounterCheck::Fit(Cycles now, std::int64_t value, std::int64_t count_sent_x4) noexcept {
  const auto fits = [&](const Candidate& c) { return !c.have_offset || value - c.sign * c.decoded == c.offset; };
  bool any = false;
  for (const Candidate& c : candidates_) any = any || (c.alive && fits(c));

  if (determined_ && !any) {
    if (out_.mismatches++ == 0) {
      const auto expected = Expected();
      out_.first_mismatch = now;
      out_.first_mismatch_sent = count_sent_x4;
      out_.first_mismatch_firmware = value;
      out_.first_mismatch_expected_min = expected ? expected->first : 0;
      out_.first_mismatch_expected_max = expected ? expected->second : 0;
    }
    return Reading::kLostEdges;
  }
  for (Candidate& c : candidates_) {
    if (!c.alive) continue;
    if (!fits(c)) {
      c.alive = false;
    } else if (!c.have_offset) {
      c.have_offset = true;
      c.offset = value - c.sign * c.decoded;
    }
  }
  if (!any) {
    out_.convention_mismatch = true;
    out_.convention_mismatch_at = now;
    out_.fit_last_sent = count_sent_x4;
    out_.fit_last_firmware = value;
    out_.candidates_left = 0;
    out_.scale = 0;
    out_.sign = 0;
    return Reading::kConventionMismatch;
  }
  // The survivors agree on scale and sign and the count has moved far
  // enough for a lost edge to be told from a wrong convention: from here on
  // a sample none of them fits is a lost edge.
  if (!determined_ && SameConvention() && max_count_ - min_count_ >= kConfirmCountsX4) determined_ = true;
  Publish();
  return Reading::kConsistent;
}

std::optional<std::pair<std::int64_t, std::int64_t>> CounterCheck::Expected() const noexcept {
  std::optional<std::pair<std::int64_t, std::int64_t>> range;
  for (const Candidate& c : candidates_) {
    if (!c.alive || !c.have_offset) continue;
    const std::int64_t e = c.offset + c.sign * c.decoded;
    range = range ? std::pair{std::min(range->first, e), std::max(range->second, e)} : std::pair{e, e};
  }
  return range;
}

std::string DescribeConvention(const EncoderCheck& c) {
  if (c.scale == 0) return "convention not determined";
  std::string text = "x";
  text.append(std::to_string(c.scale)).append(", sign ").append(Signed(c.sign));
  text.append(", zero ").append(Range(c.offset_min, c.offset_max));
  const int declared = int(c.scale_declared) + int(c.sign_declared) + int(c.offset_declared);
  if (declared == 3) return text + " (declared)";
  if (declared == 0) return text + " (fitted)";
  std::string d, f;
  const auto add = [](std::string& list, const char* what) {
    if (!list.empty()) list.append(", ");
    list.append(what);
  };
  add(c.scale_declared ? d : f, "scale");
  add(c.sign_declared ? d : f, "sign");
  add(c.offset_declared ? d : f, "zero");
  return text + " (declared " + d + "; fitted " + f + ")";
}

namespace {

// Why nothing could be judged, if so: the counter never written, written
// once and left, too little movement, no settled sample.
std::optional<std::string> NothingToJudge(const EncoderCheck& c, std::uint64_t edges_sent, const std::string& name,
                                          double f_cpu_hz) {
  if (!c.first_written) {
    return edges_sent > 0 ? name + " never changed from its value at reset (" + std::to_string(c.value_at_reset) +
                                ") while " + std::to_string(edges_sent) +
                                " encoder edges were sent: it is not the firmware's encoder counter, or the "
                                "firmware does not count the wired encoder pins"
                          : "no encoder edge was sent and " + name + " was never written: nothing was checked";
  }
  constexpr std::int64_t kJudgeableRange_x4 = 8;  // two quadrature cycles: every decoder counts in them
  if (c.changes_after_written == 0 && c.count_range_after_written_x4 >= kJudgeableRange_x4) {
    return name + " was written once (at " + Seconds(*c.first_written, f_cpu_hz) +
           " s) and never changed while the encoder sent edges: it is not the firmware's encoder counter, or "
           "the firmware does not count the wired encoder pins";
  }
  if (c.changes_after_written == 0 && c.count_range_after_written_x4 > 0) {
    return "too few encoder edges to judge " + name + ": after it was first written (at " +
           Seconds(*c.first_written, f_cpu_hz) + " s) the count ranged over " +
           std::to_string(c.count_range_after_written_x4) +
           " x4 counts, less than two quadrature cycles, which an x1 or x2 decoder need not see";
  }
  if (c.samples_checked == 0) {
    return "no settled sample after " + name + " was first written (at " + Seconds(*c.first_written, f_cpu_hz) +
           " s): nothing was checked";
  }
  return std::nullopt;
}

// No convention fits: what the counter and the count did, and what was declared.
std::string ConventionMismatchMessage(const EncoderCheck& c, const std::string& name, double f_cpu_hz) {
  std::string allowed;
  if (c.scale_declared || c.sign_declared || c.offset_declared) allowed = " allowed by the declaration";
  std::string message = "scale/sign mismatch (not lost edges): no x1/x2/x4, +/- convention" + allowed + " fits " +
                        name + ": it went " + std::to_string(c.fit_first_firmware) + " -> " +
                        std::to_string(c.fit_last_firmware) + " while the plant's x4 count went " +
                        std::to_string(c.fit_first_sent) + " -> " + std::to_string(c.fit_last_sent);
  if (c.fit_last_sent != c.fit_first_sent) {
    char ratio[32];
    std::snprintf(
        ratio, sizeof ratio, "%.3g",
        4.0 * double(c.fit_last_firmware - c.fit_first_firmware) / double(c.fit_last_sent - c.fit_first_sent));
    message += std::string(" (") + ratio + " counts per quadrature cycle)";
  }
  if (c.scale_declared || c.sign_declared || c.offset_declared) {
    std::string declared;
    if (c.scale_declared) declared += " scale";
    if (c.sign_declared) declared += " sign";
    if (c.offset_declared) declared += " zero (its value at power-on)";
    message += "; declared:" + declared;
  }
  message += " (at " + Seconds(*c.convention_mismatch_at, f_cpu_hz) +
             " s; a firmware that counts an edge later than the settle time, e.g. with interrupts off, looks "
             "the same)";
  return message;
}

}  // namespace

CounterVerdict JudgeCounter(const EncoderCheck& c, std::uint64_t edges_sent, const std::string& symbol,
                            double f_cpu_hz) {
  CounterVerdict v;
  const std::string name = "`" + symbol + "`";
  if (!c.available) {
    v.message = c.unavailable_reason.empty() ? "the firmware's encoder counter " + name + " could not be read"
                                             : c.unavailable_reason;
    return v;
  }
  if (std::optional<std::string> why = NothingToJudge(c, edges_sent, name, f_cpu_hz)) {
    v.message = std::move(*why);
    return v;
  }
  if (c.convention_mismatch) {
    v.message = ConventionMismatchMessage(c, name, f_cpu_hz);
    return v;
  }
  if (c.mismatches > 0) {
    v.message = "lost edges: " + std::to_string(c.mismatches) + " of " + std::to_string(c.samples_checked) +
                " settled samples outside what a correct decoder holds (" + DescribeConvention(c) + "); first at " +
                Seconds(*c.first_mismatch, f_cpu_hz) + " s: plant count (x4) " + std::to_string(c.first_mismatch_sent) +
                ", firmware " + std::to_string(c.first_mismatch_firmware) + ", expected " +
                Range(c.first_mismatch_expected_min, c.first_mismatch_expected_max);
    return v;
  }
  v.passed = true;
  v.message = "counter consistent with the count sent at all " + std::to_string(c.samples_checked) +
              " settled samples (" +
              (c.scale == 0 ? "convention not determined: " + std::to_string(c.candidates_left) +
                                  " x1/x2/x4 conventions still fit, the count moved too little"
                            : DescribeConvention(c)) +
              ")";
  return v;
}

}  // namespace cosim
