#pragma once
// An output file that appears under its name only when complete: written to
// "<name>.partial" and renamed by Commit(). Destroyed uncommitted (a failed
// or interrupted run), the partial file is removed.
#include <cstdio>
#include <filesystem>

namespace cosim {

class AtomicFile {
 public:
  // Throws InputError naming the file if it cannot be created.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() const noexcept { return file_; }
  void Write(const char* data, std::size_t size) noexcept { std::fwrite(data, 1, size, file_); }
  // Closes and renames; throws InputError if a write or the rename failed
  // (e.g. a full disk; the partial file is then removed too).
  void Commit();
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::FILE* file_ = nullptr;
};

}  // namespace cosim
