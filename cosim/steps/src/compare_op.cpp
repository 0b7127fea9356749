#include "cosim/compare_op.h"

#include <cmath>

namespace cosim {

bool Compare(CompareOp op, double value, double threshold) noexcept {
  switch (op) {
    case CompareOp::kBelow:
      return value < threshold;
    case CompareOp::kAbove:
      return value > threshold;
    case CompareOp::kAtMost:
      return value <= threshold;
    case CompareOp::kAtLeast:
      return value >= threshold;
    case CompareOp::kAbsBelow:
      return std::fabs(value) < threshold;
    case CompareOp::kAbsAbove:
      return std::fabs(value) > threshold;
  }
  return false;
}

std::string_view CompareSymbol(CompareOp op) noexcept {
  switch (op) {
    case CompareOp::kBelow:
      return "<";
    case CompareOp::kAbove:
      return ">";
    case CompareOp::kAtMost:
      return "<=";
    case CompareOp::kAtLeast:
      return ">=";
    case CompareOp::kAbsBelow:
      return "abs<";
    case CompareOp::kAbsAbove:
      return "abs>";
  }
  return "?";
}

std::optional<CompareOp> CompareOpFromKey(std::string_view key) noexcept {
  if (key == "below") return CompareOp::kBelow;
  if (key == "above") return CompareOp::kAbove;
  if (key == "at_most") return CompareOp::kAtMost;
  if (key == "at_least") return CompareOp::kAtLeast;
  if (key == "abs_below") return CompareOp::kAbsBelow;
  if (key == "abs_above") return CompareOp::kAbsAbove;
  return std::nullopt;
}

}  // namespace cosim
