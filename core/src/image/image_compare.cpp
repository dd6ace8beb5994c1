#include "gw/image/image_compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace gw::image {

namespace {

int channel_difference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

}  // namespace

std::string CompareResult::describe() const {
  if (!same_size) return "the pictures differ in size";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%ld pixels (%.4f%%) differ by more than %d, allowed %.4f%%; largest channel "
                "difference %d",
                differing_pixels, 100.0 * differing_fraction, tolerance.channel_tolerance,
                100.0 * tolerance.max_differing_fraction, max_channel_difference);
  return buf;
}

CompareResult compare_images(const RgbaImage& cand, const RgbaImage& ref,
                             const CompareTolerance& tol) {
  CompareResult r;
  r.tolerance = tol;
  r.same_size = cand.width == ref.width && cand.height == ref.height;
  if (!r.same_size || cand.width == 0 || cand.height == 0) return r;
  r.max_channel_difference = 0;
  for (int y = 0; y < cand.height; ++y) {
    for (int x = 0; x < cand.width; ++x) {
      const int d = channel_difference(cand.at(x, y), ref.at(x, y));
      r.max_channel_difference = std::max(r.max_channel_difference, d);
      if (d > tol.channel_tolerance) ++r.differing_pixels;
    }
  }
  r.differing_fraction = double(r.differing_pixels) / (double(cand.width) * cand.height);
  r.matches = r.differing_fraction <= tol.max_differing_fraction;
  return r;
}

RgbaImage difference_image(const RgbaImage& cand, const RgbaImage& ref,
                           const CompareTolerance& tol) {
  RgbaImage out(cand.width, cand.height);
  for (int y = 0; y < cand.height; ++y) {
    for (int x = 0; x < cand.width; ++x) {
      const std::uint8_t* c = cand.at(x, y);
      std::uint8_t* o = out.at(x, y);
      const bool inside = x < ref.width && y < ref.height;
      const int d = inside ? channel_difference(c, ref.at(x, y)) : 255;
      const auto grey = static_cast<std::uint8_t>((int(c[0]) + c[1] + c[2]) / 12);
      if (d > tol.channel_tolerance) {
        o[0] = static_cast<std::uint8_t>(std::min(255, 128 + d));
        o[1] = o[2] = 0;
      } else {
        o[0] = o[1] = o[2] = grey;
      }
      o[3] = 255;
    }
  }
  return out;
}

}  // namespace gw::image
