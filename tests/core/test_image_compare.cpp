#include <gtest/gtest.h>

#include <filesystem>

#include "gw/image/image_compare.hpp"
#include "gw/load_error.hpp"

namespace gw::image {

namespace {

RgbaImage grey(int w, int h, std::uint8_t v) {
  RgbaImage img(w, h);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = i % 4 == 3 ? 255 : v;
  return img;
}

}  // namespace

TEST(ImageCompare, IdenticalPicturesMatch) {
  const RgbaImage a = grey(100, 100, 100);
  const CompareResult r = compare_images(a, a, {});
  EXPECT_TRUE(r.matches);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_EQ(r.max_channel_difference, 0);
}

TEST(ImageCompare, CountsPixelsAboveTheChannelTolerance) {
  const RgbaImage a = grey(100, 100, 100);
  RgbaImage b = a;
  b.at(3, 4)[1] = 130;    // differs by 30 > 24
  b.at(50, 50)[0] = 120;  // differs by 20: within tolerance
  CompareResult r = compare_images(b, a, {24, 0.002});
  EXPECT_EQ(r.differing_pixels, 1);
  EXPECT_DOUBLE_EQ(r.differing_fraction, 1e-4);
  EXPECT_EQ(r.max_channel_difference, 30);
  EXPECT_TRUE(r.matches);
  r = compare_images(b, a, {24, 0.00005});  // allow less than one pixel in 10,000
  EXPECT_FALSE(r.matches);
  const RgbaImage diff = difference_image(b, a, {24, 0.002});
  EXPECT_EQ(diff.at(3, 4)[0], 158);  // 128 + 30
  EXPECT_EQ(diff.at(3, 4)[1], 0);
  EXPECT_EQ(diff.at(50, 50)[0], diff.at(50, 50)[1]);  // grey
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
  const CompareResult r = compare_images(grey(10, 10, 0), grey(10, 11, 0), {255, 1.0});
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.matches);
  EXPECT_EQ(r.describe(), "the pictures differ in size");
}

TEST(ImageCompare, PngRoundTripAndBadFile) {
  const auto dir = std::filesystem::temp_directory_path() / "gw_image_compare_test";
  std::filesystem::create_directories(dir);
  RgbaImage a = grey(7, 5, 40);
  a.at(6, 4)[2] = 250;
  write_png((dir / "a.png").string(), a);
  const RgbaImage b = read_png((dir / "a.png").string());
  EXPECT_EQ(b.width, 7);
  EXPECT_EQ(b.height, 5);
  EXPECT_EQ(b.pixels, a.pixels);
  EXPECT_THROW(read_png((dir / "missing.png").string()), LoadError);
  std::filesystem::remove_all(dir);
}

}  // namespace gw::image
