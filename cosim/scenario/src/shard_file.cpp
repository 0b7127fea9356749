#include "cosim/shard_file.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>

#include "cosim/atomic_file.h"
#include "cosim/input_error.h"
#include "cosim/report_text.h"
#include "cosim/utf8.h"

namespace cosim {
namespace {

constexpr std::string_view kFormat = "cosim-shard-1";

// Exact: the shortest text that reads back as the same double; the
// infinities and NaN as strings (JSON has none).
std::string Num(double v) {
  if (std::isnan(v)) return "\"nan\"";
  if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
  return ShortestDouble(v);
}

std::string ShardExpectationJson(const ExpectationResult& e) {
  return "{\"name\": " + JsonString(e.name) + ", \"passed\": " + (e.passed ? "true" : "false") +
         ", \"message\": " + JsonString(e.message) + ", \"measured\": " + (e.measured ? Num(*e.measured) : "null") +
         ", \"unit\": " + JsonString(e.unit) + ", \"line\": " + std::to_string(e.source_line) + "}";
}

std::string Strings(const std::vector<std::string>& list) {
  std::string j = "[";
  for (std::size_t i = 0; i < list.size(); ++i) j += (i == 0 ? "" : ", ") + JsonString(list[i]);
  return j + "]";
}

std::string OptionalWhole(const std::optional<std::uint64_t>& n) { return n ? std::to_string(*n) : "null"; }

std::string Report(const RunReport& r) {
  std::string j = "{\"scenario_name\": " + JsonString(r.scenario_name) +
                  ", \"scenario_file\": " + JsonString(r.scenario_file.string()) +
                  ", \"label\": " + JsonString(r.label) + ", \"controller\": " + JsonString(r.controller) +
                  ", \"outcome\": " + JsonString(std::string(OutcomeName(r.outcome))) +
                  ", \"outcome_detail\": " + JsonString(r.outcome_detail) + ", \"simulated_s\": " + Num(r.simulated_s) +
                  ", \"wall_s\": " + Num(r.wall_s) + ",\n     \"results\": [";
  for (std::size_t i = 0; i < r.results.size(); ++i) j += (i == 0 ? "" : ", ") + ShardExpectationJson(r.results[i]);
  j += "],\n     \"metrics\": [";
  for (std::size_t i = 0; i < r.metrics.size(); ++i) {
    j += (i == 0 ? "" : ", ") + std::string("[") + JsonString(r.metrics[i].name) + ", " + Num(r.metrics[i].value) + "]";
  }
  j += "], \"notes\": " + Strings(r.notes) + ", \"needs_elf\": " + Strings(r.needs_elf) +
       ", \"end_stops\": {\"count\": " + std::to_string(r.end_stops.count) + ", \"first\": [";
  for (std::size_t i = 0; i < r.end_stops.first.size(); ++i) {
    const EndStopHit& h = r.end_stops.first[i];
    j += std::string(i == 0 ? "" : ", ") + "[" + Num(h.t_s) + ", " + (h.far_stop ? "true" : "false") + ", " +
         Num(h.impact_speed_m_per_s) + "]";
  }
  j += "]}, \"end_stops_checked\": " + std::string(r.end_stops_checked ? "true" : "false") +
       ", \"csv\": " + JsonString(r.csv_path.string()) + ", \"exit_code\": " + std::to_string(r.exit_code) +
       ", \"flash_bytes\": " + OptionalWhole(r.flash_bytes) + ", \"ram_bytes\": " + OptionalWhole(r.ram_bytes) + "}";
  return j;
}

// --- reading (yaml-cpp reads this JSON: it is YAML 1.2 flow text) ---

struct Reader {
  std::string file;
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& what) const {
    throw InputError(file + ":" + std::to_string(at.Mark().line + 1) + ": expected " + what + " in a shard file");
  }
  YAML::Node Field(const YAML::Node& map, const char* key) const {
    const YAML::Node v = map[key];
    if (!v.IsDefined()) Fail(map, std::string("a field `") + key + "`");
    return v;
  }
  std::string String(const YAML::Node& map, const char* key) const {
    const YAML::Node v = Field(map, key);
    if (!v.IsScalar()) Fail(v, std::string("a string for `") + key + "`");
    return v.Scalar();
  }
  double Number(const YAML::Node& v) const {
    if (!v.IsScalar()) Fail(v, "a number");
    const std::string& s = v.Scalar();
    if (s == "nan") return std::nan("");
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    double d = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
    if (ec != std::errc{} || end != s.data() + s.size()) Fail(v, "a number, got `" + s + "`");
    return d;
  }
  std::uint64_t Whole(const YAML::Node& v) const {
    if (!v.IsScalar()) Fail(v, "a whole number");
    std::uint64_t n = 0;
    const std::string& s = v.Scalar();
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (ec != std::errc{} || end != s.data() + s.size()) Fail(v, "a whole number, got `" + s + "`");
    return n;
  }
  std::optional<std::uint64_t> OptionalWhole(const YAML::Node& v) const {
    if (v.IsNull()) return std::nullopt;
    return Whole(v);
  }
  bool Bool(const YAML::Node& v) const {
    if (!v.IsScalar() || (v.Scalar() != "true" && v.Scalar() != "false")) Fail(v, "true or false");
    return v.Scalar() == "true";
  }
  std::vector<std::string> Strings(const YAML::Node& v) const {
    if (!v.IsSequence()) Fail(v, "a list");
    std::vector<std::string> out;
    for (const YAML::Node& s : v) out.push_back(s.Scalar());
    return out;
  }
  Outcome OutcomeOf(const YAML::Node& map) const {
    const std::string name = String(map, "outcome");
    for (int k = 0; k <= int(Outcome::kInterrupted); ++k) {
      if (OutcomeName(Outcome(k)) == name) return Outcome(k);
    }
    Fail(map["outcome"], "an outcome, got `" + name + "`");
  }
  RunReport ReportOf(const YAML::Node& m) const {
    RunReport r;
    r.scenario_name = String(m, "scenario_name");
    r.scenario_file = String(m, "scenario_file");
    r.label = String(m, "label");
    r.controller = String(m, "controller");
    r.outcome = OutcomeOf(m);
    r.outcome_detail = String(m, "outcome_detail");
    r.simulated_s = Number(Field(m, "simulated_s"));
    r.wall_s = Number(Field(m, "wall_s"));
    for (const YAML::Node& e : Field(m, "results")) {
      ExpectationResult x;
      x.name = String(e, "name");
      x.passed = Bool(Field(e, "passed"));
      x.message = String(e, "message");
      if (!Field(e, "measured").IsNull()) x.measured = Number(e["measured"]);
      x.unit = String(e, "unit");
      x.source_line = int(Whole(Field(e, "line")));
      r.results.push_back(std::move(x));
    }
    for (const YAML::Node& v : Field(m, "metrics")) {
      if (!v.IsSequence() || v.size() != 2) Fail(v, "a [name, value] pair");
      r.metrics.push_back(MetricValue{v[0].Scalar(), Number(v[1])});
    }
    r.notes = Strings(Field(m, "notes"));
    r.needs_elf = Strings(Field(m, "needs_elf"));
    const YAML::Node stops = Field(m, "end_stops");
    r.end_stops.count = Whole(Field(stops, "count"));
    for (const YAML::Node& h : Field(stops, "first")) {
      if (!h.IsSequence() || h.size() != 3) Fail(h, "a [t_s, far, speed] hit");
      r.end_stops.first.push_back(EndStopHit{Number(h[0]), Bool(h[1]), Number(h[2])});
    }
    r.end_stops_checked = Bool(Field(m, "end_stops_checked"));
    r.csv_path = String(m, "csv");
    const YAML::Node code = Field(m, "exit_code");
    r.exit_code = int(Whole(code));
    r.flash_bytes = OptionalWhole(Field(m, "flash_bytes"));
    r.ram_bytes = OptionalWhole(Field(m, "ram_bytes"));
    return r;
  }
};

}  // namespace

bool InShard(std::size_t run_index, std::uint32_t shard, std::uint32_t shards) {
  return shards <= 1 || run_index % shards == shard - 1;
}

std::uint64_t FileHash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read");
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h = (h ^ static_cast<unsigned char>(*it)) * 0x100000001B3ull;
  }
  return h;
}

std::string ShardFileName(const std::string& stem, std::uint32_t shard, std::uint32_t shards) {
  return stem + ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".json";
}

std::string ShardJson(const ShardFile& s) {
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.scenario_hash));
  std::string j = "{\"format\": " + JsonString(std::string(kFormat)) +
                  ",\n \"scenario_file\": " + JsonString(s.scenario_file.string()) +
                  ",\n \"scenario_hash\": " + JsonString(hash) +
                  ",\n \"seed\": " + (s.seed ? std::to_string(*s.seed) : "null") +
                  ",\n \"duration_s\": " + (s.duration_s ? Num(*s.duration_s) : "null") +
                  ",\n \"shard\": " + std::to_string(s.shard) + ",\n \"shards\": " + std::to_string(s.shards) +
                  ",\n \"total_runs\": " + std::to_string(s.total_runs) + ",\n \"runs\": [";
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    j += std::string(i == 0 ? "\n" : ",\n") + "  {\"index\": " + std::to_string(s.run_indices[i]) +
         ",\n   \"report\": " + Report(s.runs[i]) + "}";
  }
  return j + "\n ]}\n";
}

void WriteShardFile(const std::filesystem::path& path, const ShardFile& shard) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::string text = ShardJson(shard);
  AtomicFile file(path);
  file.Write(text.data(), text.size());
  file.Commit();
}

ShardFile ReadShardFile(const std::filesystem::path& path) {
  const Reader r{path.string()};
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw InputError(path.string() + ":" + std::to_string(e.mark.line + 1) + ": expected a shard file (JSON), got " +
                     e.msg);
  }
  if (!root.IsMap() || !root["format"].IsDefined() || root["format"].Scalar() != kFormat) {
    throw InputError(path.string() + ": expected a shard file (`format: " + std::string(kFormat) +
                     "`), got another file");
  }
  ShardFile s;
  s.scenario_file = r.String(root, "scenario_file");
  s.scenario_hash = std::stoull(r.String(root, "scenario_hash"), nullptr, 16);
  if (!r.Field(root, "seed").IsNull()) s.seed = r.Whole(root["seed"]);
  if (!r.Field(root, "duration_s").IsNull()) s.duration_s = r.Number(root["duration_s"]);
  s.shard = std::uint32_t(r.Whole(r.Field(root, "shard")));
  s.shards = std::uint32_t(r.Whole(r.Field(root, "shards")));
  s.total_runs = r.Whole(r.Field(root, "total_runs"));
  for (const YAML::Node& run : r.Field(root, "runs")) {
    s.run_indices.push_back(r.Whole(r.Field(run, "index")));
    s.runs.push_back(r.ReportOf(r.Field(run, "report")));
  }
  return s;
}

}  // namespace cosim
