// The `expect:` list: what must hold for the run to pass.
#include <regex>
#include <set>

#include "cosim/scenario_parameters.h"
#include "loader_sections.h"

namespace cosim::detail {
namespace {

const std::vector<std::string_view> kKinds = {"signal",          "metric",           "serial_seen",
                                              "serial_not_seen", "no_encoder_loss",  "no_watchdog_reset",
                                              "outcome",         "max_end_stop_hits"};
const std::vector<std::string_view>& kOutcomes = OutcomeNames();

}  // namespace

const std::vector<std::string_view>& OutcomeNames() {
  static const std::vector<std::string_view> names = {"completed", "fell",           "crashed",
                                                      "hung",      "watchdog_reset", "wall_clock_limit"};
  return names;
}

namespace {

// during: [from, to] | from: / to: | at_end: true; times inside the run.
void ReadWindow(const MapReader& map, const LoadFacts& facts, Expectation& e) {
  const YamlContext& ctx = map.ctx();
  const bool has_during = map.Has("during");
  const bool has_from_to = map.Has("from") || map.Has("to");
  const bool has_end = map.Has("at_end");
  if (int(has_during) + int(has_from_to) + int(has_end) > 1) {
    ctx.Fail(map.node(), "expected one of `during`, `from`/`to` or `at_end` in " + map.Where() + ", got more");
  }
  auto time = [&](const YAML::Node& n, const std::string& field) {
    return ReadQuantity(ctx, n, field, Dimension::kTime, 0.0, facts.duration_s, false);
  };
  if (has_during) {
    const YAML::Node d = map.Get("during");
    if (!d.IsSequence() || d.size() != 2) {
      ctx.Expected(d, "a window [from, to], e.g. [2 s, 30 s], for " + Backticked(map.Field("during")));
    }
    e.from_s = time(d[0], map.Field("during") + "[0]");
    e.to_s = time(d[1], map.Field("during") + "[1]");
    if (*e.to_s < e.from_s) {
      ctx.Expected(d[1], "a window end at or after its start (" + FormatSi(e.from_s, Dimension::kTime) + ") for " +
                             Backticked(map.Field("during") + "[1]"));
    }
  }
  if (map.Has("from")) e.from_s = time(map.Get("from"), map.Field("from"));
  if (map.Has("to")) {
    e.to_s = time(map.Get("to"), map.Field("to"));
    if (*e.to_s < e.from_s) {
      ctx.Expected(map.Get("to"), "a window end at or after its start (" + FormatSi(e.from_s, Dimension::kTime) +
                                      ") for " + Backticked(map.Field("to")));
    }
  }
  if (has_end && ReadBool(ctx, map.Get("at_end"), map.Field("at_end"))) {
    e.from_s = facts.duration_s;
    e.to_s = facts.duration_s;
  }
}

std::string DefaultName(const Expectation& e, const std::string& what) {
  std::string name = what;
  if (e.from_s > 0.0 || e.to_s) {
    name += " during [" + FormatSi(e.from_s, Dimension::kTime) + ", " +
            (e.to_s ? FormatSi(*e.to_s, Dimension::kTime) : std::string("end")) + "]";
  }
  return name;
}

// The one kind of check an entry names, and whether the rest of it fits that kind.
std::string ReadKind(const YamlContext& ctx, const YAML::Node& entry, const MapReader& map, const LoadFacts& facts) {
  std::string kind;
  for (std::string_view k : kKinds) {
    if (!map.Has(k)) continue;
    if (!kind.empty()) {
      ctx.Fail(map.KeyMark(k), "expected one kind of check in " + map.Where() + ", got both `" + kind + "` and `" +
                                   std::string(k) + "`");
    }
    kind = k;
  }
  if (kind.empty()) {
    ctx.Fail(entry,
             "expected one of signal, metric, serial_seen, serial_not_seen, no_encoder_loss, "
             "no_watchdog_reset, outcome, max_end_stop_hits in " +
                 map.Where() + ", got none");
  }
  const bool takes_comparison = kind == "signal" || kind == "metric";
  if (!takes_comparison) {
    const std::string op = ReadOperatorKey(map, false);
    if (!op.empty()) ctx.Fail(map.KeyMark(op), "expected no comparison for a `" + kind + "` check, got `" + op + "`");
  }
  if (map.Has("reference") && kind != "metric") {
    ctx.Fail(map.KeyMark("reference"), "expected `reference` only with a `metric`, got it with `" + kind + "`");
  }
  const bool firmware_only =
      kind == "serial_seen" || kind == "serial_not_seen" || kind == "no_encoder_loss" || kind == "no_watchdog_reset";
  if (facts.model_controller && firmware_only) {
    ctx.Fail(map.KeyMark(kind),
             "expected a check a model controller run can make, got `" + kind + "` (it needs firmware)");
  }
  return kind;
}

// The check itself, by kind; returns what it checks, for its default name.
std::string ReadCheck(const YamlContext& ctx, const MapReader& map, const std::string& kind, Expectation& e) {
  std::string what;
  if (kind == "signal") {
    e.kind = Expectation::Kind::kBound;
    e.condition = ReadCondition(map);
    const std::string op = ReadOperatorKey(map, true);
    what = map.Get("signal").Scalar() + " " + op + " " + map.Get(op).Scalar();
  } else if (kind == "metric") {
    e.kind = Expectation::Kind::kMetric;
    const YAML::Node m = map.Get("metric");
    const std::string metric = ReadString(ctx, m, map.Field("metric"));
    const MetricSpec* spec = FindMetric(metric);
    if (spec == nullptr) {
      std::string known;
      for (const MetricSpec& s : Metrics()) known += (known.empty() ? "" : ", ") + std::string(s.name);
      ctx.Expected(m, "a metric (" + known + ") for " + Backticked(map.Field("metric")));
    }
    e.metric = metric;
    const std::string op = ReadOperatorKey(map, true);
    e.condition.op = ReadCompareOp(map, op);
    e.condition.value = ReadQuantity(ctx, map.Get(op), map.Field(op), spec->dimension);
    if (map.Has("reference")) {
      e.reference_m = ReadQuantity(ctx, map.Get("reference"), map.Field("reference"), Dimension::kLength);
    }
    what = metric + " " + op + " " + map.Get(op).Scalar();
  } else if (kind == "serial_seen" || kind == "serial_not_seen") {
    e.kind = kind == "serial_seen" ? Expectation::Kind::kSerialSeen : Expectation::Kind::kSerialNotSeen;
    const YAML::Node p = map.Get(kind);
    e.pattern = ReadString(ctx, p, map.Field(kind));
    try {
      std::regex re(e.pattern, std::regex::ECMAScript);
    } catch (const std::regex_error& err) {
      ctx.Fail(p, "expected an ECMAScript regular expression for " + Backticked(map.Field(kind)) + ", got " +
                      Backticked(e.pattern) + " (" + err.what() + ")");
    }
    what = kind + " /" + e.pattern + "/";
  } else if (kind == "no_encoder_loss" || kind == "no_watchdog_reset") {
    e.kind = kind == "no_encoder_loss" ? Expectation::Kind::kNoEncoderLoss : Expectation::Kind::kNoWatchdogReset;
    const YAML::Node v = map.Get(kind);
    if (!(v.IsScalar() && v.Scalar() == "true")) ctx.Expected(v, "true for " + Backticked(map.Field(kind)));
    what = kind;
  } else if (kind == "max_end_stop_hits") {
    // A count, not a comparison: `max_end_stop_hits: 0` is "never hits a stop".
    e.kind = Expectation::Kind::kEndStopHits;
    e.max_end_stop_hits = ReadUnsigned(ctx, map.Get(kind), map.Field(kind));
    what = "at most " + std::to_string(e.max_end_stop_hits) + " end-stop hits";
  } else {
    e.kind = Expectation::Kind::kOutcome;
    e.outcome = ReadChoice(ctx, map.Get("outcome"), map.Field("outcome"), kOutcomes);
    what = "outcome " + e.outcome;
  }

  return what;
}

// The entry's name (given, or made from what it checks), unique in the list.
void ReadName(const YamlContext& ctx, const YAML::Node& entry, const MapReader& map, const std::string& what,
              std::set<std::string>& names, Expectation& e) {
  if (map.Has("name")) {
    e.name = ReadString(ctx, map.Get("name"), map.Field("name"));
    if (e.name.empty()) ctx.Expected(map.Get("name"), "a non-empty name for " + Backticked(map.Field("name")));
  } else {
    e.name = DefaultName(e, what);
  }
  if (!names.insert(e.name).second) {
    ctx.Fail(map.Has("name") ? map.Get("name") : entry,
             "expected a name no other expectation has (JUnit shows each once), got a second " + Backticked(e.name));
  }
}

}  // namespace

void ReadExpectations(const YamlContext& ctx, const YAML::Node& node, const LoadFacts& facts,
                      std::vector<Expectation>& expectations) {
  RequireList(ctx, node, "expect");
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = "expect[" + std::to_string(i) + "]";
    std::vector<std::string_view> keys{"name", "during", "from", "to", "at_end", "reference"};
    keys.insert(keys.end(), kKinds.begin(), kKinds.end());
    keys.insert(keys.end(), kConditionKeys.begin(), kConditionKeys.end());
    const MapReader map(ctx, node[i], path, keys);
    Expectation e;
    e.source_line = node[i].Mark().line + 1;
    const std::string kind = ReadKind(ctx, node[i], map, facts);
    ReadWindow(map, facts, e);
    const std::string what = ReadCheck(ctx, map, kind, e);
    ReadName(ctx, node[i], map, what, names, e);
    expectations.push_back(std::move(e));
  }
}

}  // namespace cosim::detail
