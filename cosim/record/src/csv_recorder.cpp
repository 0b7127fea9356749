#include "cosim/csv_recorder.h"

#include <charconv>
#include <cmath>

namespace cosim {

std::optional<SampleColumn> FindSampleColumn(std::string_view name) noexcept {
  for (int i = 0; i < kSampleColumnCount; ++i) {
    if (kSampleColumns[std::size_t(i)].name == name) return SampleColumn(i);
  }
  return std::nullopt;
}

char* FormatNumber(char* out, char* end, double value, bool integer) noexcept {
  if (!std::isfinite(value)) {
    const char* text = std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    while (*text != '\0' && out < end) *out++ = *text++;
    return out;
  }
  if (integer) return std::to_chars(out, end, static_cast<long long>(std::llround(value))).ptr;
  // Shortest representation that reads back to the same double: exact and
  // identical on every run.
  return std::to_chars(out, end, value).ptr;
}

CsvRecorder::CsvRecorder(const std::filesystem::path& path, const std::vector<std::string>& firmware_columns)
    : file_(path), firmware_count_(int(firmware_columns.size())) {
  std::string header;
  for (int i = 0; i < kSampleColumnCount; ++i) {
    if (i > 0) header += ',';
    header += kSampleColumns[std::size_t(i)].name;
  }
  for (const auto& name : firmware_columns) header += "," + name;
  header += '\n';
  file_.Write(header.data(), header.size());
}

void CsvRecorder::Add(const Sample& sample) noexcept {
  char line[64 * (kSampleColumnCount + kMaxFirmwareColumns)];
  char* out = line;
  char* const end = line + sizeof line;
  for (int i = 0; i < kSampleColumnCount; ++i) {
    if (i > 0) *out++ = ',';
    out = FormatNumber(out, end, sample.values[std::size_t(i)], kSampleColumns[std::size_t(i)].integer);
  }
  for (int i = 0; i < firmware_count_; ++i) {
    *out++ = ',';
    out = FormatNumber(out, end, sample.firmware[std::size_t(i)], false);
  }
  *out++ = '\n';
  file_.Write(line, std::size_t(out - line));
}

}  // namespace cosim
