#pragma once
// Writes samples as CSV: the fixed columns of sample.h, then one column per
// firmware variable. Rows are formatted with std::to_chars into a buffer
// (no iostreams, no locale, no allocation per row), and the file is renamed
// into place by Commit().
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/atomic_file.h"
#include "cosim/sample.h"

namespace cosim {

class CsvRecorder {
 public:
  // firmware_columns: header names of Sample::firmware[0..n), e.g. "fw_encoder_count".
  CsvRecorder(const std::filesystem::path& path, const std::vector<std::string>& firmware_columns);
  void Add(const Sample& sample) noexcept;
  void Commit() { file_.Commit(); }
  const std::filesystem::path& path() const noexcept { return file_.path(); }

 private:
  AtomicFile file_;
  int firmware_count_;
};

// Appends a number as the CSV writes it (shortest exact form, or an integer).
char* FormatNumber(char* out, char* end, double value, bool integer) noexcept;

}  // namespace cosim
