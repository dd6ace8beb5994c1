#include <gtest/gtest.h>

#include <cmath>

#include "gw/score/savitzky_golay.hpp"

using gw::score::round_to;
using gw::score::savgol_filter;

namespace {

const std::vector<double> kSignal = {0.3, -1.2, 2.5, 0.7, 4.1, -0.6, 1.9, 3.3, -2.2, 0.8, 1.4, 2.9};

void expect_near_all(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << "at " << i;
}

}  // namespace

// Values printed by scipy 1.10's savgol_filter(x, window, polyorder, deriv, delta=0.1).
TEST(SavitzkyGolay, MatchesScipyForAnEvenWindow) {
  expect_near_all(savgol_filter(kSignal, 8, 2, 0, 0.1),
                  {-0.0583333333333, 0.441666666667, 0.896428571429, 1.30595238095, 2.415625,
                   1.534375, 1.1125, 0.31875, 0.329761904762, 0.675, 1.45119047619, 2.65833333333});
}

TEST(SavitzkyGolay, MatchesScipyForDerivatives) {
  expect_near_all(savgol_filter(kSignal, 5, 3, 2, 0.1),
                  {61.4285714286, 61.4285714286, 61.4285714286, -165.714285714, 7.14285714286,
                   45.7142857143, -38.5714285714, -84.2857142857, 98.5714285714, 165.714285714,
                   -214.285714286, -594.285714286});
  expect_near_all(savgol_filter(kSignal, 5, 2, 1, 0.1),
                  {-2.78571428571, 3.35714285714, 9.5, 2.8, -2.5, 3, -8.7, -1.3, -3.5, 2.8,
                   19.3714285714, 35.9428571429});
  // A window as long as the signal: one polynomial, its slope at every sample.
  expect_near_all(savgol_filter(kSignal, 12, 2, 1, 0.1),
                  {2.28046953047, 2.02922077922, 1.77797202797, 1.52672327672, 1.27547452547,
                   1.02422577423, 0.772977022977, 0.521728271728, 0.27047952048, 0.0192307692308,
                   -0.232017982018, -0.483266733267});
}

TEST(SavitzkyGolay, AnOddWindowReproducesAQuadratic) {
  std::vector<double> q;
  for (int i = 0; i < 20; ++i) q.push_back(0.5 * i * i - 3 * i + 1);
  expect_near_all(savgol_filter(q, 7, 2), q);
  std::vector<double> slope;
  for (int i = 0; i < 20; ++i) slope.push_back((i - 3.0) / 0.1);
  expect_near_all(savgol_filter(q, 7, 2, 1, 0.1), slope);
}

// NAVSIM's window of 8: scipy centres an even window half a sample off its convolution, so on a
// line the interior reads half a sample late while the edges (fitted) are exact.
TEST(SavitzkyGolay, AnEvenWindowReadsTheInteriorHalfASampleLate) {
  std::vector<double> line;
  for (int i = 0; i < 16; ++i) line.push_back(2.0 * i);
  const auto y = savgol_filter(line, 8, 2);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(y[i], 2.0 * i, 1e-9);
  for (int i = 4; i < 12; ++i) EXPECT_NEAR(y[i], 2.0 * (i + 0.5), 1e-9);
  for (int i = 12; i < 16; ++i) EXPECT_NEAR(y[i], 2.0 * i, 1e-9);
}

TEST(SavitzkyGolay, RejectsAWindowLongerThanTheSignal) {
  EXPECT_THROW(savgol_filter({1, 2, 3}, 5, 2), std::invalid_argument);
  EXPECT_THROW(savgol_filter({1, 2, 3}, 3, 3), std::invalid_argument);
}

TEST(SavitzkyGolay, RoundsHalfToEvenAsNumpy) {
  EXPECT_EQ(round_to(0.125, 2), 0.12);
  EXPECT_EQ(round_to(2.4000000049, 8), 2.4);
}
