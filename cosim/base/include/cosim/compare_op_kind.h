#pragma once

namespace cosim {

// A comparison, as the file's keys name them (below, above, at_most,
// at_least, abs_below, abs_above): wait conditions, expectations and Monte
// Carlo quantile bounds. cosim/compare_op.h evaluates and names them.
enum class CompareOp { kBelow, kAbove, kAtMost, kAtLeast, kAbsBelow, kAbsAbove };

}  // namespace cosim
