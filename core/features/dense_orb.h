// Dense ORB descriptors: on a regular grid of the map rather than only where
// FAST fires, at one or more scales, each oriented by its patch's intensity
// centroid as ORB orients its own keypoints. Terrain is mostly texture, and
// FAST keypoints on it are sparse (a 1024² aerial map gives ~10 k); the
// reference code offers a dense detector too (rost_vision's `Dense`).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/features/dictionaries.h"

namespace curio::features {

struct DenseOrbGrid {
  int step = 4;    // pixels between grid points in x and y
  int scales = 1;  // patch 31 px at the map's resolution, then on images halved each further scale
};

// One descriptor per grid point (x, y multiples of step inside the image) and
// scale; `where` gets the grid point of each. Border patches see the image
// mirrored (BORDER_REFLECT_101), so every grid point gets its descriptors. The
// map is processed in row bands, so memory stays bounded on large maps.
// Throws std::invalid_argument for a step outside [1, 256] or scales outside [1, 4].
std::vector<OrbDescriptor> dense_orb_descriptors(const cv::Mat& grey, const DenseOrbGrid& grid,
                                                 std::vector<cv::Point>* where = nullptr);

// The orientation ORB gives a patch: the angle (degrees in [0, 360)) from the
// centre to the intensity centroid of a disc of radius 15, at every pixel.
// Exposed for tests; grey is 8-bit, the result CV_32F of the same size.
cv::Mat intensity_centroid_angles(const cv::Mat& grey);

}  // namespace curio::features
