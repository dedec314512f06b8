// Distinct colours for topic labels, so labelled maps read at a glance.
#pragma once

#include <cstdint>

namespace curio {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// A fixed, high-contrast colour for label k (cycles after the first 20 with
// shifted lightness so larger K still get distinct colours).
Rgb label_colour(int k);

}  // namespace curio
