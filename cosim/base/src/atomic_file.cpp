#include "cosim/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "cosim/input_error.h"

namespace cosim {

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  partial_ = path_;
  partial_ += ".partial";
  file_ = std::fopen(partial_.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError(partial_.string() + ": cannot create (" + std::strerror(errno) + ")");
  }
  // Large buffer: the per-sample writes then cost a memcpy.
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
  }
}

void AtomicFile::Commit() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  const int close_errno = errno;
  file_ = nullptr;
  if (failed || close_failed) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw InputError(path_.string() + ": write failed" +
                     (close_failed ? std::string(" (") + std::strerror(close_errno) + ")" : std::string()));
  }
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw InputError(path_.string() + ": cannot rename from " + partial_.string() + " (" + ec.message() + ")");
  }
}

}  // namespace cosim
