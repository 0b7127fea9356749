#pragma once
// libelf's Elf* as an owning handle: elf_end on every way out.
#include <libelf.h>

#include <memory>

namespace cosim {

struct ElfEnd {
  void operator()(Elf* e) const noexcept { elf_end(e); }
};
using ElfHandle = std::unique_ptr<Elf, ElfEnd>;

}  // namespace cosim
