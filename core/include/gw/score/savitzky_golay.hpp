#pragma once

#include <vector>

namespace gw::score {

// scipy.signal.savgol_filter(x, window, polyorder, deriv, delta) in its default mode 'interp', as
// NAVSIM's comfort metrics call it: the interior from the least-squares polynomial over each
// window (an even window evaluates half a sample late: scipy's centre for an even window is
// window / 2 - 0.5 while its convolution is aligned to window / 2 - 1), the first and last
// window / 2 values from one polynomial fitted to the first and last window. Needs
// polyorder < window <= x.size().
std::vector<double> savgol_filter(const std::vector<double>& x, int window, int polyorder,
                                  int deriv = 0, double delta = 1.0);

// numpy.round(x, decimals): half to even.
double round_to(double x, int decimals);

}  // namespace gw::score
