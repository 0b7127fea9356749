#pragma once
// The exception for a problem with what the user gave cosim, not with what the
// firmware did: a file's contents (scenario, ELF, HEX), a command-line value,
// an output path, or a resource the run needs (a write that fails on a full
// disk). `cosim` exits 2 for it from every subcommand; the message is one line
// naming the file and the value.
#include <stdexcept>
#include <string>

namespace cosim {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cosim
