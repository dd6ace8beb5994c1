// The role colours stay apart for everyone: pairwise CIE76 distances under normal vision and
// under the Machado, Oliveira and Fernandes (2009) simulation of protanopia, deuteranopia and
// tritanopia at full severity, and the attention-edge ramp apart from every role.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "render/colour.hpp"

namespace gw::viewer {
namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

const std::array<std::pair<const char*, Mat3>, 4> kVision{{
    {"normal", {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}},
    {"protan",
     {{{0.152286, 1.052583, -0.204868},
       {0.114503, 0.786281, 0.099216},
       {-0.003882, -0.048116, 1.051998}}}},
    {"deutan",
     {{{0.367322, 0.860646, -0.227968},
       {0.280085, 0.672501, 0.047413},
       {-0.011820, 0.042940, 0.968881}}}},
    {"tritan",
     {{{1.255528, -0.076749, -0.178779},
       {-0.078411, 0.930809, 0.147602},
       {0.004733, 0.691367, 0.303900}}}},
}};

double to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double to_srgb(double l) {
  l = std::clamp(l, 0.0, 1.0);
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

// sRGB -> simulated sRGB -> CIE L*a*b* (D65).
Vec3 lab_as_seen(const Rgba& c, const Mat3& m) {
  const Vec3 lin{to_linear(c.r), to_linear(c.g), to_linear(c.b)};
  Vec3 seen{};
  for (int i = 0; i < 3; ++i) {
    double v = 0;
    for (int j = 0; j < 3; ++j) v += m[i][j] * lin[j];
    seen[i] = to_linear(to_srgb(v));
  }
  const double x = (0.4124 * seen[0] + 0.3576 * seen[1] + 0.1805 * seen[2]) / 0.95047;
  const double y = 0.2126 * seen[0] + 0.7152 * seen[1] + 0.0722 * seen[2];
  const double z = (0.0193 * seen[0] + 0.1192 * seen[1] + 0.9505 * seen[2]) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

double distance(const Rgba& a, const Rgba& b, const Mat3& m) {
  const Vec3 p = lab_as_seen(a, m), q = lab_as_seen(b, m);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

struct Role {
  const char* name;
  Rgba colour;
};

const std::vector<Role> kRoles{{"ego", palette::kEgo},
                               {"neighbour", palette::kSelected},
                               {"trimmed", palette::kCandidate},
                               {"excluded", palette::kExcluded},
                               {"inspected", palette::kInspected},
                               {"chosen plan", palette::kChosenPlan},
                               {"ground truth", palette::kGroundTruth},
                               {"default plan", palette::kDefaultPlan},
                               {"collision", palette::kCollision},
                               {"bookmark", palette::kBookmark}};

TEST(Palette, RolesAreDistinctUnderEveryColourVisionDeficiency) {
  for (const auto& [vision, m] : kVision) {
    for (std::size_t i = 0; i < kRoles.size(); ++i) {
      EXPECT_GE(distance(kRoles[i].colour, palette::kBackground, m), 40)
          << kRoles[i].name << " on the background, " << vision;
      for (std::size_t j = i + 1; j < kRoles.size(); ++j) {
        EXPECT_GE(distance(kRoles[i].colour, kRoles[j].colour, m), 10)
            << kRoles[i].name << " vs " << kRoles[j].name << ", " << vision;
      }
    }
  }
}

TEST(Palette, NormalVisionSeesRolesFarApart) {
  for (std::size_t i = 0; i < kRoles.size(); ++i) {
    for (std::size_t j = i + 1; j < kRoles.size(); ++j) {
      EXPECT_GE(distance(kRoles[i].colour, kRoles[j].colour, kVision[0].second), 25)
          << kRoles[i].name << " vs " << kRoles[j].name;
    }
  }
}

TEST(Palette, TheChosenPlanIsTheTopOfTheConfidenceMap) {
  EXPECT_EQ(sequential(1.0f).packed(), palette::kChosenPlan.packed());
}

// Strong and middling edges collide with no role and stand out from the background.
TEST(Palette, AttentionEdgesCollideWithNoRole) {
  for (float u : {0.5f, 0.75f, 1.0f}) {
    const Rgba edge = attention_colour(u);
    for (const auto& [vision, m] : kVision) {
      EXPECT_GE(distance(edge, palette::kBackground, m), 20) << "u " << u << ", " << vision;
      for (const Role& r : kRoles) {
        EXPECT_GE(distance(edge, r.colour, m), 15)
            << "edge " << u << " vs " << r.name << ", " << vision;
      }
    }
  }
}

TEST(Palette, AttentionRampGrowsWithTheWeight) {
  const Rgba& bg = palette::kBackground;
  double last = -1;
  for (float u = 0; u <= 1.0f; u += 0.125f) {
    const double d = distance(attention_colour(u), bg, kVision[0].second);
    EXPECT_GT(d, last) << u;
    last = d;
  }
}

}  // namespace
}  // namespace gw::viewer
