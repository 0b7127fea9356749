#include "cosim/comparison_report.h"

#include <cstdio>

#include "cosim/atomic_file.h"
#include "cosim/report_text.h"
#include "text_format.h"

namespace cosim {
namespace {

std::string Verdict(const ComparedQuantity& q) {
  if (q.exceeded) return "EXCEEDED";
  if (!q.checked) return q.differs ? "differs (not checked)" : "same";
  return q.differs ? "within tolerance" : "same";
}

std::string Padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  AtomicFile file(path);
  file.Write(text.data(), text.size());
  file.Commit();
}

std::string RunJson(const RunOutputs& r) {
  return "{\"dir\": " + JsonString(r.dir.string()) + ", \"stem\": " + JsonString(r.stem) + "}";
}

}  // namespace

std::string ComparisonText(const RunComparison& c) {
  std::string t = "compare         A " + c.a.dir.string() + " (" + c.a.stem + ")\n" + "                B " +
                  c.b.dir.string() + " (" + c.b.stem + ")\n";
  for (const ComparedQuantity& q : c.quantities) {
    t += Padded(q.kind, 16) + q.name + ": " + q.summary + (q.exceeded ? "  EXCEEDED" : "") + "\n";
  }
  for (const std::string& note : c.notes) t += "note            " + note + "\n";
  if (c.divergence_s) {
    t += "divergence      at t = " + detail::Seconds(*c.divergence_s) + " (" + c.divergence_in + ")";
    if (c.signal_divergence_s && *c.signal_divergence_s != *c.divergence_s) {
      t += "; the recorded signals at t = " + detail::Seconds(*c.signal_divergence_s) + " (" + c.signal_divergence_in +
           ")";
    }
    t += "\n";
  }
  std::size_t exceeded = 0, differing = 0;
  for (const ComparedQuantity& q : c.quantities) {
    exceeded += q.exceeded ? 1 : 0;
    differing += q.differs ? 1 : 0;
  }
  t += "compared        " + std::to_string(c.quantities.size()) + " quantities: " + std::to_string(differing) +
       " differ, " + std::to_string(exceeded) + " beyond tolerance\n";
  return t;
}

std::string ComparisonJson(const RunComparison& c) {
  std::string j =
      "{\n  \"a\": " + RunJson(c.a) + ",\n  \"b\": " + RunJson(c.b) +
      ",\n  \"exceeded\": " + (c.exceeded() ? "true" : "false") +
      ",\n  \"divergence_s\": " + (c.divergence_s ? JsonNumber(*c.divergence_s) : "null") +
      ",\n  \"divergence_in\": " + (c.divergence_s ? JsonString(c.divergence_in) : "null") +
      ",\n  \"signal_divergence_s\": " + (c.signal_divergence_s ? JsonNumber(*c.signal_divergence_s) : "null") +
      ",\n  \"signal_divergence_in\": " + (c.signal_divergence_s ? JsonString(c.signal_divergence_in) : "null") +
      ",\n  \"quantities\": [";
  for (std::size_t i = 0; i < c.quantities.size(); ++i) {
    const ComparedQuantity& q = c.quantities[i];
    j += (i == 0 ? "\n" : ",\n") + std::string("    {\"kind\": ") + JsonString(q.kind) +
         ", \"name\": " + JsonString(q.name) + ", \"differs\": " + (q.differs ? "true" : "false") +
         ", \"checked\": " + (q.checked ? "true" : "false") + ", \"exceeded\": " + (q.exceeded ? "true" : "false");
    for (const auto& [key, value] : q.numbers)
      j += ", " + JsonString(key) + ": " + (value ? JsonNumber(*value) : "null");
    j += ", \"summary\": " + JsonString(q.summary) + "}";
  }
  j += c.quantities.empty() ? "],\n" : "\n  ],\n";
  j += "  \"notes\": [";
  for (std::size_t i = 0; i < c.notes.size(); ++i) j += (i == 0 ? "" : ", ") + JsonString(c.notes[i]);
  j += "]\n}\n";
  return j;
}

std::string ComparisonJUnit(const RunComparison& c) {
  std::size_t failures = 0;
  for (const ComparedQuantity& q : c.quantities) failures += q.exceeded ? 1 : 0;
  const std::string suite = XmlEscape("compare[" + c.b.stem + " vs " + c.a.stem + "]");
  const std::string counts = "tests=\"" + std::to_string(c.quantities.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"0\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"cosim compare\" " + counts + ">\n";
  x += "  <testsuite name=\"" + suite + "\" " + counts + ">\n";
  x += "    <properties>\n      <property name=\"baseline\" value=\"" + XmlEscape(c.a.dir.string()) + "\"/>\n" +
       "      <property name=\"run\" value=\"" + XmlEscape(c.b.dir.string()) + "\"/>\n";
  if (c.divergence_s) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", *c.divergence_s);
    x += "      <property name=\"divergence_s\" value=\"" + std::string(t) + "\"/>\n";
  }
  if (c.signal_divergence_s) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", *c.signal_divergence_s);
    x += "      <property name=\"signal_divergence_s\" value=\"" + std::string(t) + "\"/>\n";
  }
  x += "    </properties>\n";
  for (const ComparedQuantity& q : c.quantities) {
    x += "    <testcase classname=\"" + suite + "." + XmlEscape(q.kind) + "\" name=\"" + XmlEscape(q.name) + "\">\n";
    if (q.exceeded) {
      x += "      <failure message=\"" + XmlEscape(q.name + ": " + q.summary) + "\"/>\n";
    } else {
      x += "      <system-out>" + XmlEscape(Verdict(q) + ": " + q.summary) + "</system-out>\n";
    }
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

void WriteComparisonReports(const RunComparison& c, const std::filesystem::path& json,
                            const std::filesystem::path& junit) {
  WriteFile(json, ComparisonJson(c));
  WriteFile(junit, ComparisonJUnit(c));
}

}  // namespace cosim
