#include "gw/score/savitzky_golay.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace gw::score {

namespace {

double factorial_ratio(int k, int deriv) {  // k! / (k - deriv)!
  double r = 1;
  for (int i = k - deriv + 1; i <= k; ++i) r *= i;
  return r;
}

// (VᵀV)⁻¹Vᵀ for the polynomial basis t^0 .. t^polyorder at abscissae t.
Eigen::MatrixXd fit_operator(const Eigen::VectorXd& t, int polyorder) {
  const Eigen::Index n = t.size();
  Eigen::MatrixXd V(n, polyorder + 1);
  for (Eigen::Index m = 0; m < n; ++m) {
    for (int k = 0; k <= polyorder; ++k) V(m, k) = std::pow(t[m], k);
  }
  return V.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(n, n));
}

// Weights w such that sum_m w[m] x[m] is the deriv-th derivative at `at` of the fitted polynomial.
Eigen::VectorXd weights_at(const Eigen::MatrixXd& fit, int polyorder, int deriv, double at) {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(polyorder + 1);
  for (int k = deriv; k <= polyorder; ++k)
    e[k] = factorial_ratio(k, deriv) * std::pow(at, k - deriv);
  return fit.transpose() * e;
}

struct FilterWeights {
  Eigen::VectorXd interior;
  std::vector<Eigen::VectorXd> head, tail;  // the first and last window / 2 outputs
};

const FilterWeights& filter_weights(int window, int polyorder, int deriv) {
  thread_local std::map<std::tuple<int, int, int>, FilterWeights> cache;
  const auto key = std::make_tuple(window, polyorder, deriv);
  if (const auto it = cache.find(key); it != cache.end()) return it->second;
  FilterWeights w;
  // scipy's abscissae for the interior: m - pos, pos = window / 2 - 0.5 when even.
  const double pos = window % 2 == 0 ? window / 2 - 0.5 : (window - 1) / 2;
  Eigen::VectorXd t(window), local(window);
  for (int m = 0; m < window; ++m) t[m] = m - pos, local[m] = m;
  w.interior = weights_at(fit_operator(t, polyorder), polyorder, deriv, 0.0);
  const Eigen::MatrixXd edge = fit_operator(local, polyorder);
  const int half = window / 2;
  for (int i = 0; i < half; ++i) {
    w.head.push_back(weights_at(edge, polyorder, deriv, i));
    w.tail.push_back(weights_at(edge, polyorder, deriv, window - half + i));
  }
  return cache.emplace(key, std::move(w)).first->second;
}

}  // namespace

std::vector<double> savgol_filter(const std::vector<double>& x, int window, int polyorder,
                                  int deriv, double delta) {
  const int n = static_cast<int>(x.size());
  if (!(polyorder < window) || window > n || polyorder < 0 || deriv < 0)
    throw std::invalid_argument("savgol_filter: needs 0 <= polyorder < window <= samples");
  const double scale = std::pow(delta, -deriv);
  const FilterWeights& w = filter_weights(window, polyorder, deriv);
  std::vector<double> y(x.size());
  // scipy convolves with the window aligned at (window - 1) / 2 before the output sample.
  const int shift = (window - 1) / 2, half = window / 2;
  for (int i = half; i < n - half; ++i) {
    double s = 0;
    for (int m = 0; m < window; ++m)
      s += w.interior[m] * x[static_cast<std::size_t>(i - shift + m)];
    y[static_cast<std::size_t>(i)] = s * scale;
  }
  for (int i = 0; i < half; ++i) {
    double head = 0, tail = 0;
    for (int m = 0; m < window; ++m) {
      head += w.head[static_cast<std::size_t>(i)][m] * x[static_cast<std::size_t>(m)];
      tail += w.tail[static_cast<std::size_t>(i)][m] * x[static_cast<std::size_t>(n - window + m)];
    }
    y[static_cast<std::size_t>(i)] = head * scale;
    y[static_cast<std::size_t>(n - half + i)] = tail * scale;
  }
  return y;
}

double round_to(double x, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::nearbyint(x * f) / f;
}

}  // namespace gw::score
