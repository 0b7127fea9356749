// The two CSV recordings, streamed row by row side by side: memory does not
// grow with the runs' length.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "cosim/compare_defaults.h"
#include "cosim/comparison.h"
#include "cosim/input_error.h"
#include "text_format.h"

namespace cosim {
namespace {

class CsvReader {
 public:
  explicit CsvReader(std::filesystem::path path) : path_(std::move(path)), in_(path_, std::ios::binary) {
    if (!in_) throw InputError(path_.string() + ": expected a readable CSV recording, got none at this path");
    std::string header;
    if (!std::getline(in_, header) || header.empty())
      throw InputError(path_.string() + ":1: expected a CSV header, got none");
    line_ = 1;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = header.find(',', start);
      columns_.push_back(header.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (columns_.front() != "time_s") {
      throw InputError(path_.string() + ":1: expected `time_s` as the first column, got `" + columns_.front() + "`");
    }
    values_.resize(columns_.size());
  }

  // The next row into values(); false at the end.
  bool Next() {
    std::string row;
    if (!std::getline(in_, row)) return false;
    ++line_;
    const char* p = row.data();
    const char* end = p + row.size();
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      auto [next, error] = std::from_chars(p, end, values_[i]);
      const bool separator_ok = i + 1 < columns_.size() ? (next < end && *next == ',') : next == end;
      if (error != std::errc() || !separator_ok) {
        throw InputError(path_.string() + ":" + std::to_string(line_) + ": expected " +
                         std::to_string(columns_.size()) + " numbers (" + columns_[i] + " is number " +
                         std::to_string(i + 1) + "), got `" + row.substr(0, 80) + "`");
      }
      p = next + 1;
    }
    return true;
  }

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& values() const { return values_; }
  const std::filesystem::path& path() const { return path_; }
  int line() const { return line_; }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::vector<std::string> columns_;
  std::vector<double> values_;
  int line_ = 0;
};

struct ColumnStats {
  std::string name;
  std::size_t index_a = 0, index_b = 0;
  std::optional<double> tolerance;
  double max_abs = 0.0;
  double max_at_s = 0.0;
  double sum_squares = 0.0;
  std::optional<double> parted_at_s;
};

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The columns both recordings have, with their tolerances; a quantity
// naming the ones only one has.
std::vector<ColumnStats> MatchColumns(const CsvReader& a, const CsvReader& b, const CompareConfig& config,
                                      std::vector<ComparedQuantity>& out) {
  std::map<std::string, std::size_t> b_index;
  for (std::size_t i = 1; i < b.columns().size(); ++i) b_index[b.columns()[i]] = i;
  std::vector<ColumnStats> stats;
  std::vector<std::string> only_a, only_b;
  for (std::size_t i = 1; i < a.columns().size(); ++i) {
    const std::string& name = a.columns()[i];
    const auto it = b_index.find(name);
    if (it == b_index.end()) {
      only_a.push_back(name);
      continue;
    }
    ColumnStats s;
    s.name = name;
    s.index_a = i;
    s.index_b = it->second;
    s.tolerance = ColumnTolerance(config, name);
    stats.push_back(std::move(s));
    b_index.erase(it);
  }
  for (std::size_t i = 1; i < b.columns().size(); ++i) {
    if (b_index.count(b.columns()[i]) != 0) only_b.push_back(b.columns()[i]);
  }
  if (!only_a.empty() || !only_b.empty()) {
    ComparedQuantity q{"columns", "columns"};
    q.differs = q.exceeded = true;
    q.summary = (only_a.empty() ? std::string() : "only in A: " + Joined(only_a)) +
                (!only_a.empty() && !only_b.empty() ? "; " : "") +
                (only_b.empty() ? std::string() : "only in B: " + Joined(only_b));
    out.push_back(std::move(q));
  }
  return stats;
}

// How far the two recordings ran side by side, and beyond.
struct RowCounts {
  std::size_t rows = 0, extra_a = 0, extra_b = 0;
  double last_t_s = 0.0, end_a_s = 0.0, end_b_s = 0.0;
};

void FoldRow(const CsvReader& a, const CsvReader& b, double t_s, std::vector<ColumnStats>& stats) {
  for (ColumnStats& s : stats) {
    const double delta = b.values()[s.index_b] - a.values()[s.index_a];
    const double magnitude = std::isnan(delta) ? INFINITY : std::abs(delta);
    if (magnitude > s.max_abs) {
      s.max_abs = magnitude;
      s.max_at_s = t_s;
    }
    s.sum_squares += std::isfinite(delta) ? delta * delta : 0.0;
    if (!s.parted_at_s && s.tolerance && magnitude > *s.tolerance) s.parted_at_s = t_s;
  }
}

RowCounts StreamRows(CsvReader& a, CsvReader& b, std::vector<ColumnStats>& stats) {
  RowCounts n;
  bool more_a = a.Next(), more_b = b.Next();
  for (; more_a && more_b; more_a = a.Next(), more_b = b.Next()) {
    const double t_s = a.values()[0];
    if (std::abs(t_s - b.values()[0]) > 1e-9 * std::max(1.0, std::abs(t_s))) {
      throw InputError(b.path().string() + ":" + std::to_string(b.line()) + ": expected the sample times of " +
                       a.path().string() + " (t = " + std::to_string(t_s) + " s on its line " +
                       std::to_string(a.line()) + "), got t = " + std::to_string(b.values()[0]) +
                       " s: record both runs at one sample period");
    }
    ++n.rows;
    n.last_t_s = t_s;
    FoldRow(a, b, t_s, stats);
  }
  // Counting the rows left over (one of the runs ended sooner).
  n.end_a_s = n.end_b_s = n.last_t_s;
  for (; more_a; more_a = a.Next()) ++n.extra_a, n.end_a_s = a.values()[0];
  for (; more_b; more_b = b.Next()) ++n.extra_b, n.end_b_s = b.values()[0];
  return n;
}

ComparedQuantity SamplesQuantity(const RowCounts& n) {
  ComparedQuantity q{"samples", "samples"};
  q.numbers = {{"a", double(n.rows + n.extra_a)}, {"b", double(n.rows + n.extra_b)}};
  q.differs = q.exceeded = n.extra_a != n.extra_b;
  if (q.differs) {
    q.summary = "A has " + std::to_string(n.rows + n.extra_a) + " samples to t = " + detail::Seconds(n.end_a_s) +
                ", B " + std::to_string(n.rows + n.extra_b) + " to t = " + detail::Seconds(n.end_b_s) +
                " (compared up to " + detail::Seconds(n.last_t_s) + ")";
    q.parted_at_s = n.last_t_s;
  } else {
    q.summary = std::to_string(n.rows) + " samples each, to t = " + detail::Seconds(n.last_t_s);
  }
  return q;
}

ComparedQuantity SignalQuantity(const ColumnStats& s, std::size_t rows) {
  const std::string_view unit = ColumnUnit(s.name);
  ComparedQuantity q{"signal", s.name};
  const double rms = rows > 0 ? std::sqrt(s.sum_squares / double(rows)) : 0.0;
  q.differs = s.max_abs > 0.0;
  q.checked = s.tolerance.has_value();
  q.exceeded = s.parted_at_s.has_value();
  q.parted_at_s = s.parted_at_s;
  q.numbers = {{"max_abs", s.max_abs},
               {"max_at_s", q.differs ? std::optional(s.max_at_s) : std::nullopt},
               {"rms", rms},
               {"tolerance", s.tolerance},
               {"parted_at_s", s.parted_at_s}};
  if (!q.differs) {
    q.summary = "identical";
    return q;
  }
  q.summary = "max " + detail::WithUnit(s.max_abs, unit) + " at " + detail::Seconds(s.max_at_s) + ", rms " +
              detail::WithUnit(rms, unit);
  if (!s.tolerance) {
    q.summary += " (not checked)";
  } else if (s.parted_at_s) {
    q.summary += "; beyond " + detail::WithUnit(*s.tolerance, unit) + " from t = " + detail::Seconds(*s.parted_at_s);
  } else {
    q.summary += "; within " + detail::WithUnit(*s.tolerance, unit);
  }
  return q;
}

}  // namespace

std::vector<ComparedQuantity> CompareRecordings(const std::filesystem::path& a_csv, const std::filesystem::path& b_csv,
                                                const CompareConfig& config) {
  CsvReader a(a_csv), b(b_csv);
  std::vector<ComparedQuantity> out;
  std::vector<ColumnStats> stats = MatchColumns(a, b, config, out);
  const RowCounts n = StreamRows(a, b, stats);
  out.push_back(SamplesQuantity(n));
  for (const ColumnStats& s : stats) out.push_back(SignalQuantity(s, n.rows));
  return out;
}

}  // namespace cosim
