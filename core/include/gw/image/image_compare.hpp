#pragma once

#include <string>

#include "gw/image/rgba_image.hpp"

namespace gw::image {

// A pixel differs when any of its channels differs by more than `channel_tolerance` (0..255);
// two pictures match when they have the same size and at most `max_differing_fraction` of
// their pixels differ.
struct CompareTolerance {
  int channel_tolerance = 24;
  double max_differing_fraction = 0.002;
};

struct CompareResult {
  bool same_size = false;
  long differing_pixels = 0;
  double differing_fraction = 1.0;
  int max_channel_difference = 255;
  bool matches = false;
  std::string describe() const;  // one line: "12 of 1440000 pixels (0.0008%) differ by > 24; ..."
  CompareTolerance tolerance;
};

CompareResult compare_images(const RgbaImage& candidate, const RgbaImage& reference,
                             const CompareTolerance& tol);

// The candidate dimmed to grey with every differing pixel in red (brighter for larger
// differences); for pictures of different sizes, the candidate's size with the overlap compared.
RgbaImage difference_image(const RgbaImage& candidate, const RgbaImage& reference,
                           const CompareTolerance& tol);

}  // namespace gw::image
