#include "cosim/elf_image.h"

#include <gelf.h>
#include <libelf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>

#include "cosim/input_error.h"
#include "elf_handle.h"

namespace cosim {
namespace {

// Larger than any AVR ELF with debug information; a bigger file is refused
// before it is read into memory.
constexpr std::uintmax_t kMaxElfBytes = 64u << 20;

// simavr's avr_mcu_section.h: a .mmcu section is {tag, length, data} records,
// tag 1 the MCU's name.
constexpr std::uint8_t kMmcuTagName = 1;

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string() + ": " + what);
}

// A section's bytes as libelf gives them, checked: present in the file and as
// long as the header says.
std::vector<std::uint8_t> SectionBytes(const std::filesystem::path& path, Elf_Scn* scn, const GElf_Shdr& shdr,
                                       const char* name) {
  if (shdr.sh_type == SHT_NOBITS) return {};
  Elf_Data* data = elf_getdata(scn, nullptr);
  if (shdr.sh_size == 0) return {};
  if (data == nullptr || data->d_buf == nullptr || data->d_size != shdr.sh_size) {
    Fail(path, std::string("ELF section ") + name + " is cut short or unreadable");
  }
  const auto* bytes = static_cast<const std::uint8_t*>(data->d_buf);
  return std::vector<std::uint8_t>(bytes, bytes + data->d_size);
}

std::string MmcuName(const std::vector<std::uint8_t>& section) {
  std::size_t i = 0;
  while (i + 2 <= section.size()) {
    const std::uint8_t tag = section[i];
    const std::size_t length = section[i + 1];
    if (tag == 0 || i + 2 + length > section.size()) break;
    if (tag == kMmcuTagName) {
      const auto* begin = reinterpret_cast<const char*>(section.data() + i + 2);
      return std::string(begin, strnlen(begin, length));
    }
    i += 2 + length;
  }
  return {};
}

void CheckFits(const std::filesystem::path& path, const char* what, std::size_t bytes, std::uint64_t room) {
  if (bytes > room) {
    Fail(path, std::string(what) + " of " + std::to_string(bytes) + " bytes does not fit the " + std::to_string(room) +
                   " bytes of the MCU");
  }
}

struct FlashSection {
  std::string name;
  std::uint32_t address;
  std::vector<std::uint8_t> bytes;
  bool code;
};

// Widens the image to hold `others` at their addresses (erased flash, 0xFF,
// in between), refusing one that overlaps .text + .data or another, or
// leaves the flash; code sections move the end of the code (a jump there is
// not outside it).
void PlaceOtherSections(const std::filesystem::path& path, std::vector<FlashSection>& others, const ElfLimits& limits,
                        ElfImage& image) {
  if (others.empty()) return;
  std::sort(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.address < b.address; });
  std::uint64_t first = image.flash_base, end = image.flash_base + image.flash.size();
  for (const FlashSection& s : others) {
    const std::uint64_t s_end = std::uint64_t(s.address) + s.bytes.size();
    if (s_end > limits.flash_bytes) {
      Fail(path, "ELF section " + s.name + " ends past the flash (" + std::to_string(limits.flash_bytes) + " bytes)");
    }
    first = std::min<std::uint64_t>(first, s.address);
    end = std::max(end, s_end);
  }
  std::vector<std::uint8_t> flash(std::size_t(end - first), 0xFF);
  std::vector<bool> used(flash.size(), false);
  auto place = [&](const std::string& name, std::uint64_t address, const std::vector<std::uint8_t>& bytes) {
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      const std::size_t at = std::size_t(address - first) + i;
      if (used[at]) Fail(path, "ELF section " + name + " overlaps other code or data in the flash");
      used[at] = true;
      flash[at] = bytes[i];
    }
  };
  place(".text and .data", image.flash_base, image.flash);
  for (const FlashSection& s : others) {
    place(s.name, s.address, s.bytes);
    image.flash_bytes_used += std::uint32_t(s.bytes.size());
    if (s.code)
      image.code_end_byte = std::max<std::uint32_t>(image.code_end_byte, s.address + std::uint32_t(s.bytes.size()));
  }
  image.flash_base = std::uint32_t(first);
  image.flash = std::move(flash);
}

}  // namespace

ElfImage ReadElfImage(const std::filesystem::path& path, const ElfLimits& limits) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) Fail(path, "cannot read the ELF file: " + ec.message());
  if (size > kMaxElfBytes) Fail(path, "ELF file of " + std::to_string(size) + " bytes is larger than any AVR firmware");
  std::ifstream in(path, std::ios::binary);
  std::vector<char> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) Fail(path, "cannot read the ELF file");

  if (elf_version(EV_CURRENT) == EV_NONE) throw std::runtime_error("libelf is out of date");
  ElfHandle elf(elf_memory(file.data(), file.size()));
  GElf_Ehdr ehdr;
  if (!elf || elf_kind(elf.get()) != ELF_K_ELF || gelf_getehdr(elf.get(), &ehdr) == nullptr) {
    Fail(path, "unreadable ELF");
  }
  std::size_t names_index = 0;
  if (elf_getshdrstrndx(elf.get(), &names_index) != 0) Fail(path, "ELF has no section names");

  ElfImage image;
  std::vector<std::uint8_t> text, data;
  std::vector<FlashSection> others;  // other sections in the flash: a bootloader's, a far table's
  bool have_text = false;
  std::uint64_t ram_bytes = 0;
  Elf_Scn* scn = nullptr;
  while ((scn = elf_nextscn(elf.get(), scn)) != nullptr) {
    GElf_Shdr shdr;
    if (gelf_getshdr(scn, &shdr) == nullptr) Fail(path, "ELF section header unreadable");
    const char* name = elf_strptr(elf.get(), names_index, shdr.sh_name);
    if (name == nullptr) continue;
    const std::string section = name;
    if (section == ".data" || section == ".bss" || section == ".noinit") ram_bytes += shdr.sh_size;
    if (section == ".text") {
      text = SectionBytes(path, scn, shdr, name);
      image.flash_base = std::uint32_t(shdr.sh_addr);
      have_text = shdr.sh_addr < limits.flash_bytes;
      if (!have_text) Fail(path, "ELF .text starts outside the flash");
    } else if (section == ".data") {
      data = SectionBytes(path, scn, shdr, name);
    } else if (section == ".eeprom") {
      image.eeprom = SectionBytes(path, scn, shdr, name);
    } else if (section == ".fuse") {
      image.fuses = SectionBytes(path, scn, shdr, name);
    } else if (section == ".lock") {
      const std::vector<std::uint8_t> lock = SectionBytes(path, scn, shdr, name);
      if (!lock.empty()) image.lockbits = lock.front();
    } else if (section == ".mmcu") {
      image.mmcu = MmcuName(SectionBytes(path, scn, shdr, name));
    } else if ((shdr.sh_flags & SHF_ALLOC) != 0 && shdr.sh_type == SHT_PROGBITS && shdr.sh_size > 0 &&
               shdr.sh_addr < limits.flash_bytes) {
      // Placed in the flash by the link (--section-start, a linker script),
      // as avr-objcopy puts it in a HEX: loaded where it says.
      others.push_back({section, std::uint32_t(shdr.sh_addr), SectionBytes(path, scn, shdr, name),
                        (shdr.sh_flags & SHF_EXECINSTR) != 0});
    }
  }
  if (!have_text || text.empty()) Fail(path, "ELF has no code (.text)");
  CheckFits(path, "code and data", text.size() + data.size(), std::uint64_t(limits.flash_bytes) - image.flash_base);
  CheckFits(path, "EEPROM contents", image.eeprom.size(), limits.eeprom_bytes);
  CheckFits(path, "fuses", image.fuses.size(), limits.fuse_bytes);
  // Only reported (the run report's firmware size): a section header's size is not checked against the MCU here.
  image.ram_bytes = std::uint32_t(std::min<std::uint64_t>(ram_bytes, UINT32_MAX));
  image.code_end_byte = image.flash_base + std::uint32_t(text.size());
  image.flash = std::move(text);
  image.flash.insert(image.flash.end(), data.begin(), data.end());
  image.flash_bytes_used = std::uint32_t(image.flash.size());
  PlaceOtherSections(path, others, limits, image);
  return image;
}

}  // namespace cosim
