#include "cosim/elf_symbols.h"

#include <cxxabi.h>
#include <fcntl.h>
#include <gelf.h>
#include <libelf.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "cosim/input_error.h"
#include "elf_handle.h"

namespace cosim {
namespace {

struct FdCloser {
  void operator()(int* fd) const noexcept {
    if (*fd >= 0) ::close(*fd);
    delete fd;
  }
};
// "_ZL5ticks" -> "ticks", "_Z6OnEdgev" -> "OnEdge", "_ZL5count.lto_priv.0"
// -> "count"; "" if not mangled.
std::string PlainName(const std::string& name, bool is_function) {
  if (name.rfind("_Z", 0) != 0) return {};
  // GCC's clone suffixes (".lto_priv.0": LTO renames a static whose name
  // another translation unit also uses; ".constprop.0", ".isra.0") are not
  // part of the C++ name.
  const std::string mangled = name.substr(0, name.find('.'));
  int status = 0;
  char* demangled = abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status);
  if (status != 0 || demangled == nullptr) return {};
  std::string text(demangled);
  std::free(demangled);
  if (is_function) text = text.substr(0, text.find('('));
  return text;
}

}  // namespace

ElfSymbols ElfSymbols::Read(const std::filesystem::path& elf_path) {
  if (elf_version(EV_CURRENT) == EV_NONE) throw std::runtime_error("libelf is out of date");
  std::unique_ptr<int, FdCloser> fd(new int(::open(elf_path.c_str(), O_RDONLY)));
  if (*fd < 0) throw InputError(elf_path.string() + ": cannot open ELF");
  ElfHandle elf(elf_begin(*fd, ELF_C_READ, nullptr));
  if (!elf) throw InputError(elf_path.string() + ": cannot read ELF");

  ElfSymbols table;
  Elf_Scn* scn = nullptr;
  while ((scn = elf_nextscn(elf.get(), scn)) != nullptr) {
    GElf_Shdr shdr;
    if (gelf_getshdr(scn, &shdr) == nullptr || shdr.sh_type != SHT_SYMTAB || shdr.sh_entsize == 0) continue;
    Elf_Data* data = elf_getdata(scn, nullptr);
    if (data == nullptr) continue;
    // The data's own size, not the header's: a damaged header must not make
    // this loop over billions of absent entries.
    const auto count = data->d_size / shdr.sh_entsize;
    for (std::size_t i = 0; i < count; ++i) {
      GElf_Sym sym;
      if (gelf_getsym(data, int(i), &sym) == nullptr) continue;
      const int type = GELF_ST_TYPE(sym.st_info);
      if (type != STT_FUNC && type != STT_OBJECT) continue;
      const char* name = elf_strptr(elf.get(), shdr.sh_link, sym.st_name);
      if (name == nullptr || *name == '\0') continue;
      std::uint32_t address = std::uint32_t(sym.st_value);
      if (type == STT_OBJECT && address >= kAvrElfDataOffset) address -= kAvrElfDataOffset;
      table.symbols_.push_back(
          {name, address, std::uint32_t(sym.st_size), type == STT_FUNC, PlainName(name, type == STT_FUNC)});
    }
  }
  std::sort(table.symbols_.begin(), table.symbols_.end(),
            [](const ElfSymbol& a, const ElfSymbol& b) { return a.address < b.address; });
  for (const auto& sym : table.symbols_) {
    if (sym.is_function) table.code_end_ = std::max(table.code_end_, sym.address + sym.size_bytes);
  }
  return table;
}

std::optional<ElfSymbol> ElfSymbols::Find(const std::string& name) const {
  for (const auto& s : symbols_) {
    if (s.name == name) return s;
  }
  std::vector<const ElfSymbol*> plain;
  for (const auto& s : symbols_) {
    if (s.plain_name != name) continue;
    const bool same = std::any_of(plain.begin(), plain.end(), [&](const ElfSymbol* p) {
      return p->address == s.address && p->is_function == s.is_function;
    });
    if (!same) plain.push_back(&s);
  }
  if (plain.empty()) return std::nullopt;
  if (plain.size() > 1) {
    std::string list;
    for (const ElfSymbol* p : plain) {
      char at[16];
      std::snprintf(at, sizeof at, "0x%x", p->address);
      list += (list.empty() ? "" : ", ") + p->name + " (" + (p->is_function ? "code" : "data") + " at " + at + ")";
    }
    throw InputError("the firmware has " + std::to_string(plain.size()) + " symbols named '" + name +
                     "': name one by its ELF name: " + list);
  }
  return *plain.front();
}

std::string ElfSymbols::Describe(std::uint32_t flash_byte_address) const {
  const ElfSymbol* best = nullptr;
  for (const auto& s : symbols_) {
    if (!s.is_function || s.address > flash_byte_address) continue;
    if (best == nullptr || s.address >= best->address) best = &s;
  }
  char hex[16];
  if (best == nullptr) {
    std::snprintf(hex, sizeof hex, "0x%05x", flash_byte_address);
    return hex;
  }
  // Past the end of the last function (a jump into erased flash): naming the
  // last function would point the reader at innocent code.
  if (best->size_bytes > 0 && flash_byte_address >= code_end_) {
    std::snprintf(hex, sizeof hex, "0x%05x", code_end_);
    return std::string("beyond the code (it ends at ") + hex + ")";
  }
  std::snprintf(hex, sizeof hex, "+0x%x", flash_byte_address - best->address);
  return best->name + hex;
}

}  // namespace cosim
