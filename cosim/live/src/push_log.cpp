#include "cosim/live/push_log.h"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cosim/atomic_file.h"

namespace cosim::live {

void WritePushLog(const std::filesystem::path& path, const std::vector<PushRecord>& records) {
  AtomicFile file(path);
  std::fputs("# cycle force_n duration_s point label\n", file.get());
  for (const PushRecord& r : records) {
    // %.17g: the replay gets the very same doubles.
    std::fprintf(file.get(), "%" PRIu64 " %.17g %.17g %s %s\n", r.at.count, r.push.force_n, r.push.duration_s,
                 std::string(ForcePointName(r.push.point)).c_str(), r.label.empty() ? "-" : r.label.c_str());
  }
  file.Commit();
}

std::vector<PushRecord> ReadPushLog(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read the push log");
  std::vector<PushRecord> records;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    PushRecord r;
    std::uint64_t cycle = 0;
    std::string point, rest;
    bool ok = bool(fields >> cycle >> r.push.force_n >> r.push.duration_s >> point >> r.label) && !(fields >> rest) &&
              r.push.duration_s >= 0.0;
    if (const auto named = ForcePointNamed(point)) {
      r.push.point = *named;
    } else {
      ok = false;
    }
    if (!ok) {
      throw std::invalid_argument(path.string() + ":" + std::to_string(number) +
                                  ": expected 'cycle force_n duration_s cart|tip|com label', got '" + line + "'");
    }
    if (!records.empty() && cycle < records.back().at.count) {
      throw std::invalid_argument(path.string() + ":" + std::to_string(number) + ": cycle " + std::to_string(cycle) +
                                  " is before the previous line's");
    }
    r.at = Cycles{cycle};
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace cosim::live
