#include "cosim/intel_hex.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>

#include "cosim/hex_text.h"
#include "cosim/input_error.h"

namespace cosim {
namespace {

// The line as written, cut and with control bytes shown as '?', for messages.
std::string Shown(std::string_view line) {
  constexpr std::size_t kMax = 24;
  std::string out;
  for (char c : line.substr(0, kMax)) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
  if (line.size() > kMax) out += "...";
  return "`" + out + "`";
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

struct DataRecord {
  std::uint32_t end;  // one past the last byte
  std::size_t line;
  std::vector<std::uint8_t> bytes;
};

class Parser {
 public:
  // `eeprom_base`: where EEPROM records start (kHexEepromBase in a firmware
  // HEX, 0 in an EEPROM-only file with flash_bytes 0).
  Parser(const std::string& file, std::uint32_t flash_bytes, const std::string& mcu, std::uint32_t eeprom_bytes,
         std::uint32_t eeprom_base)
      : file_(file), flash_bytes_(flash_bytes), mcu_(mcu), eeprom_bytes_(eeprom_bytes), eeprom_base_(eeprom_base) {}

  HexImage Parse(std::string_view text) {
    std::size_t line_number = 0;
    std::size_t eof_line = 0;
    while (!text.empty()) {
      const std::size_t newline = text.find('\n');
      std::string_view line = text.substr(0, newline);
      text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (eof_line != 0) {
        if (!line.empty()) {
          Fail(line_number, "expected nothing after the end-of-file record of line " + std::to_string(eof_line) +
                                ", got " + Shown(line));
        }
        continue;
      }
      if (Record(line_number, line)) eof_line = line_number;
    }
    if (eof_line == 0) {
      Fail(line_number + 1, "expected an end-of-file record (:00000001FF), got the end of the file: cut short?");
    }
    if (data_.empty()) Fail(eof_line, "expected data records before the end-of-file record, got none");
    HexImage image;
    for (auto& [start, d] : data_) {
      const bool eeprom = InEeprom(start);
      auto& segments = eeprom ? image.eeprom : image.segments;
      const std::uint32_t address = eeprom ? start - eeprom_base_ : start;
      if (!segments.empty() && segments.back().address + segments.back().bytes.size() == address) {
        auto& bytes = segments.back().bytes;
        bytes.insert(bytes.end(), d.bytes.begin(), d.bytes.end());
      } else {
        segments.push_back(HexSegment{address, std::move(d.bytes)});
      }
    }
    return image;
  }

 private:
  [[noreturn]] void Fail(std::size_t line, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
  }

  // One record; true for the end-of-file record.
  bool Record(std::size_t n, std::string_view line) {
    if (line.empty() || line[0] != ':') {
      Fail(n,
           "expected a record starting with `:`, got " + (line.empty() ? std::string("an empty line") : Shown(line)));
    }
    std::vector<std::uint8_t> b;
    for (std::size_t i = 1; i < line.size(); i += 2) {
      const int hi = HexDigit(line[i]);
      const int lo = i + 1 < line.size() ? HexDigit(line[i + 1]) : 0;
      if (hi < 0 || lo < 0) {
        const std::size_t bad = hi < 0 ? i : i + 1;
        Fail(n, "expected hexadecimal digits, got " + Shown(line.substr(bad, 1)) + " at column " +
                    std::to_string(bad + 1));
      }
      if (i + 1 >= line.size()) Fail(n, "expected pairs of hexadecimal digits, got an odd count " + Shown(line));
      b.push_back(std::uint8_t(hi << 4 | lo));
    }
    if (b.size() < 5)
      Fail(n, "expected a record of at least 5 bytes, got " + std::to_string(b.size()) + " " + Shown(line));
    const std::size_t count = b[0];
    if (b.size() != count + 5) {
      Fail(n, "expected " + std::to_string(count) + " data bytes (the record's length byte), got " +
                  std::to_string(b.size() - 5) + " " + Shown(line));
    }
    unsigned sum = 0;
    for (std::size_t i = 0; i + 1 < b.size(); ++i) sum += b[i];
    const std::uint8_t expected = std::uint8_t(0x100 - (sum & 0xFF));
    if (b.back() != expected) {
      Fail(n, "expected checksum " + HexText(expected, 2) + ", got " + HexText(b.back(), 2) + " " + Shown(line));
    }
    const std::uint32_t offset = std::uint32_t(b[1]) << 8 | b[2];
    const std::uint8_t type = b[3];
    const auto word = [&] { return std::uint32_t(b[4]) << 8 | b[5]; };
    const auto need = [&](std::size_t bytes, const char* what) {
      if (count != bytes) {
        Fail(n, std::string("expected ") + std::to_string(bytes) + " data bytes in " + what + ", got " +
                    std::to_string(count));
      }
    };
    switch (type) {
      case 0x00:
        AddData(n, offset, std::vector<std::uint8_t>(b.begin() + 4, b.end() - 1));
        return false;
      case 0x01:
        need(0, "an end-of-file record");
        return true;
      case 0x02:
        need(2, "an extended segment address record");
        base_ = word() << 4;
        return false;
      case 0x04:
        need(2, "an extended linear address record");
        base_ = word() << 16;
        return false;
      case 0x03:
        need(4, "a start segment address record");
        return false;  // an entry point: AVRs start at 0
      case 0x05:
        need(4, "a start linear address record");
        return false;
      default:
        Fail(n, "expected a record type 00 to 05, got " + HexText(type, 2));
    }
  }

  void AddData(std::size_t n, std::uint32_t offset, std::vector<std::uint8_t> bytes) {
    if (bytes.empty()) return;
    // objcopy splits records at 64 KiB boundaries; a wrapping one is corrupt.
    if (offset + bytes.size() > 0x10000) {
      Fail(n, "expected a data record within its 64 KiB segment, got " + std::to_string(bytes.size()) +
                  " bytes at offset " + HexText(offset, 4));
    }
    const std::uint64_t start = std::uint64_t(base_) + offset;
    const std::uint64_t end = start + bytes.size();
    const bool in_flash = end <= flash_bytes_;
    const bool in_eeprom =
        eeprom_bytes_ > 0 && start >= eeprom_base_ && end <= std::uint64_t(eeprom_base_) + eeprom_bytes_;
    if (!in_flash && !in_eeprom) {
      std::string room = flash_bytes_ > 0 ? "the " + HexText(flash_bytes_, 5) + " bytes of " + mcu_ + " flash" : "";
      if (eeprom_bytes_ > 0) {
        room += (room.empty() ? "the " : " or the ") + HexText(eeprom_bytes_, 4) + " bytes of " + mcu_ + " EEPROM at " +
                HexText(eeprom_base_, eeprom_base_ == 0 ? 4 : 6);
      }
      Fail(n, "expected data inside " + room + ", got " + std::to_string(bytes.size()) + " bytes at " +
                  HexText(std::uint32_t(start), 5) + ".." + HexText(std::uint32_t(end - 1), 5));
    }
    // Overlap: the record starting at or before `start`, and the one after it.
    auto next = data_.upper_bound(std::uint32_t(start));
    if (next != data_.end() && next->first < end) Overlap(n, start, end, next->first, next->second);
    if (next != data_.begin()) {
      const auto& [prev_start, prev] = *std::prev(next);
      if (prev.end > start) Overlap(n, start, end, prev_start, prev);
    }
    data_.emplace(std::uint32_t(start), DataRecord{std::uint32_t(end), n, std::move(bytes)});
  }

  [[noreturn]] void Overlap(std::size_t n, std::uint64_t start, std::uint64_t end, std::uint32_t other_start,
                            const DataRecord& other) const {
    const std::uint64_t from = std::max<std::uint64_t>(start, other_start);
    const std::uint64_t to = std::min<std::uint64_t>(end, other.end) - 1;
    Fail(n, "expected each flash byte written once, got " + HexText(std::uint32_t(from), 5) + ".." +
                HexText(std::uint32_t(to), 5) + " also written by line " + std::to_string(other.line));
  }

  bool InEeprom(std::uint32_t address) const noexcept {
    return eeprom_bytes_ > 0 && address >= eeprom_base_ && address - eeprom_base_ < eeprom_bytes_ &&
           (flash_bytes_ == 0 || address >= flash_bytes_);
  }

  const std::string& file_;
  std::uint32_t flash_bytes_;
  const std::string& mcu_;
  std::uint32_t eeprom_bytes_;
  std::uint32_t eeprom_base_;
  std::uint32_t base_ = 0;
  std::map<std::uint32_t, DataRecord> data_;  // by start address
};

}  // namespace

HexImage ParseIntelHex(std::string_view text, const std::string& file, std::uint32_t flash_bytes,
                       const std::string& mcu, std::uint32_t eeprom_bytes) {
  return Parser(file, flash_bytes, mcu, eeprom_bytes, kHexEepromBase).Parse(text);
}

namespace {

std::string ReadHexText(const std::filesystem::path& path, std::uint32_t flash_bytes, const std::string& mcu) {
  // Each flash byte costs at most 15 characters (a one-byte record and its
  // line end), and the address records add at most one line per 64 KiB.
  const std::uintmax_t max_bytes = 16 * std::uintmax_t(flash_bytes) + 4096;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path.string() + ": cannot read the HEX file (" + ec.message() + ")");
  if (size > max_bytes) {
    throw InputError(path.string() + ": expected an Intel HEX file of at most " + std::to_string(max_bytes) +
                     " bytes for the " + HexText(flash_bytes, 5) + " bytes of " + mcu + " flash, got " +
                     std::to_string(size) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the HEX file");
  std::string text;
  text.resize(std::size_t(size));
  in.read(text.data(), std::streamsize(size));
  text.resize(std::size_t(in.gcount()));
  return text;
}

}  // namespace

HexImage ReadIntelHex(const std::filesystem::path& path, std::uint32_t flash_bytes, const std::string& mcu,
                      std::uint32_t eeprom_bytes) {
  return ParseIntelHex(ReadHexText(path, flash_bytes + eeprom_bytes, mcu), path.string(), flash_bytes, mcu,
                       eeprom_bytes);
}

HexImage ReadEepromHex(const std::filesystem::path& path, std::uint32_t eeprom_bytes, const std::string& mcu) {
  const std::string text = ReadHexText(path, eeprom_bytes, mcu);
  // Addresses from 0 (avr-objcopy --change-section-lma .eeprom=0, the IDE's
  // .eep) unless an extended linear address record moves them to 0x810000.
  const bool based = text.find(":020000040081") != std::string::npos;
  return Parser(path.string(), 0, mcu, eeprom_bytes, based ? kHexEepromBase : 0).Parse(text);
}

}  // namespace cosim
