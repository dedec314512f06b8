// Distinct colours for topic labels, so labelled maps read at a glance.
#pragma once

#include <string>
#include <vector>

#include <cstdint>

namespace curio {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// A fixed, high-contrast colour for label k (cycles after the first 20 with
// shifted lightness so larger K still get distinct colours).
Rgb label_colour(int k);

// The palette index of a topic once topics are aligned to classes
// (colour_of_topic[t] = matched class or -1): matched topics take their class's
// colour, so a labelling reads like its ground truth; unmatched ones take
// colours after every class's. −1 (no label) stays −1.
int aligned_colour_index(int topic, const std::vector<int>& colour_of_topic);

// "#rrggbb", as the web client and SVG files want it.
std::string hex(Rgb c);

}  // namespace curio
