#pragma once
// The live view's page (cosim/live/page/live.html), compiled in.
#include <string_view>

namespace cosim::live {

std::string_view LivePage() noexcept;

}  // namespace cosim::live
