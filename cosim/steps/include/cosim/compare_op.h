#pragma once
// The comparisons of wait conditions and expectations, evaluated in one place.
#include <optional>
#include <string_view>

#include "cosim/scenario.h"

namespace cosim {

// v against threshold: v < t, v > t, v <= t, v >= t, |v| < t, |v| > t.
bool Compare(CompareOp op, double value, double threshold) noexcept;

// "<", ">", "<=", ">=", "abs<", "abs>": how reports show the comparison.
std::string_view CompareSymbol(CompareOp op) noexcept;

// The comparison a scenario key names (below, above, at_most, at_least,
// abs_below, abs_above); nullopt for any other key.
std::optional<CompareOp> CompareOpFromKey(std::string_view key) noexcept;

}  // namespace cosim
