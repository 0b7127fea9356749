#pragma once
// UTF-8 validation for text that ends up in the JSON and JUnit reports, which
// must be valid UTF-8 (RFC 8259, XML 1.0).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace cosim {

// The byte offset of the first byte that does not start a well-formed UTF-8
// sequence (overlong forms, surrogates and code points past U+10FFFF
// included), or nullopt if `text` is valid UTF-8.
std::optional<std::size_t> FirstInvalidUtf8(std::string_view text) noexcept;

// `text` with each byte that starts no well-formed sequence replaced by U+FFFD:
// for text the user did not write (what the firmware sent), which a report
// must still be able to hold.
std::string ReplaceInvalidUtf8(std::string_view text);

}  // namespace cosim
