// The recorded plan source draws what the model's replan draws: a scene recorded from the PyTorch
// reference (python -m graphworld.record), opened without a model, against the same scene replanned
// by the C++ head with the same weights. The two pictures (tests/cmake/planner.cmake) may differ
// only in the one-line "Plan source: recorded" banner at the top of the scene view, and by
// rounding.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gw/image/rgba_image.hpp"

namespace gw {

namespace {

TEST(RecordedPicture, EqualsTheReplannedPictureButForTheSourceBanner) {
  const char* recorded = std::getenv("GW_RECORDED_PNG");
  const char* replanned = std::getenv("GW_REPLANNED_PNG");
  ASSERT_TRUE(recorded && replanned) << "set GW_RECORDED_PNG and GW_REPLANNED_PNG";
  const image::RgbaImage a = image::read_png(recorded), b = image::read_png(replanned);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  image::RgbaImage diff = b;  // the replanned picture, differing pixels in magenta
  // The banner is the first text line under the scene toolbar; elsewhere colours may differ by
  // rounding only (at most 32/255, a few pixels): the recording stores trajectories in scene
  // coordinates (float32, metres from the scene origin), so a plan point comes back within
  // ~3e-5 m, which moves an anti-aliased line edge by a fraction of a pixel. A different plan
  // moves whole lines (thousands of pixels, up to 255).
  int banner = 0, elsewhere = 0, first_row = -1, worst = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
      if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) continue;
      if (first_row < 0) first_row = y;
      std::uint8_t* d = diff.at(x, y);
      d[0] = 255, d[1] = 0, d[2] = 255, d[3] = 255;
      const bool in_banner = y < first_row + 16 && x < a.width / 2;
      (in_banner ? banner : elsewhere) += 1;
      if (!in_banner) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - q[c]));
      }
    }
  }
  const std::string diff_path = std::string(recorded) + ".vs." +
                                std::filesystem::path(replanned).filename().string() + ".diff.png";
  image::write_png(diff_path, diff);
  EXPECT_GT(banner, 50) << "the banner should differ";
  EXPECT_LT(first_row, 100) << "the banner is at the top";
  EXPECT_LE(worst, 32) << elsewhere << " pixels outside the banner differ by up to " << worst
                       << "/255; see " << diff_path;
  std::printf("%d pixels differ in the banner (rows %d..%d), %d elsewhere by at most %d/255\n",
              banner, first_row, first_row + 15, elsewhere, worst);
}

}  // namespace

}  // namespace gw
