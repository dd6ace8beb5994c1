#include "gw/sim/lqr_tracker.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>

namespace gw::sim {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The regularised least-squares solution x = pinv(AᵀA + P) Aᵀ y.
// NAVSIM takes the pseudo-inverse; the normal matrix is symmetric positive definite here (A has
// full column rank in the velocity fit, P is positive definite in the curvature fit), where the
// pseudo-inverse is the inverse and a Cholesky solve gives the same to rounding, ten times faster.
VectorXd regularised_solution(const MatrixXd& A, const MatrixXd& P, const VectorXd& y) {
  const MatrixXd normal = A.transpose() * A + P;
  return normal.ldlt().solve(A.transpose() * y);
}

// NAVSIM's _make_banded_difference_matrix as it is: the second assignment overwrites the first
// for every row but the last, so the matrix is minus the identity with a single +1 in the last
// row's last column (nuPlan's true first difference has a +1 in every row).
MatrixXd navsim_difference_matrix(int rows) {
  MatrixXd m = MatrixXd::Zero(rows, rows + 1);
  for (int i = 0; i < rows; ++i) m(i, i) = -1.0;
  if (rows > 0) m(rows - 1, rows) = 1.0;
  return m;
}

// x0 + cumulative sums of derivatives·dt: n + 1 values from n derivatives.
std::vector<double> integrate(double x0, const VectorXd& derivatives, double dt) {
  std::vector<double> out(static_cast<std::size_t>(derivatives.size()) + 1);
  out[0] = x0;
  double sum = 0;
  for (Eigen::Index i = 0; i < derivatives.size(); ++i) {
    sum += derivatives[i] * dt;
    out[static_cast<std::size_t>(i) + 1] = x0 + sum;
  }
  return out;
}

}  // namespace

double normalize_angle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

LqrTracker::LqrTracker(const VehicleParameters& vehicle, Params params)
    : vehicle_(vehicle), p_(params) {}

void LqrTracker::set_reference(const EgoTrajectory& reference) {
  assert(reference.size() >= 3);
  reference_ = reference;
  const int M = static_cast<int>(reference.size()) - 1;  // displacements
  const double dt = p_.dt;

  // Velocity and acceleration from the xy displacements (a jerk penalty as regulariser).
  VectorXd y(2 * M);
  MatrixXd A = MatrixXd::Zero(2 * M, M);
  for (int i = 0; i < M; ++i) {
    const EgoSimState &a = reference[static_cast<std::size_t>(i)],
                      &b = reference[static_cast<std::size_t>(i) + 1];
    y[2 * i] = b.x - a.x;
    y[2 * i + 1] = b.y - a.y;
    const double c = std::cos(a.heading), s = std::sin(a.heading);
    A(2 * i, 0) = c * dt;
    A(2 * i + 1, 0) = s * dt;
    for (int j = 1; j <= i; ++j) {
      A(2 * i, j) = c * dt * dt;
      A(2 * i + 1, j) = s * dt * dt;
    }
  }
  MatrixXd R = MatrixXd::Zero(std::max(M - 2, 0), M);
  if (M > 2) R.rightCols(M - 1) = navsim_difference_matrix(M - 2);
  const VectorXd va = regularised_solution(A, p_.jerk_penalty * R.transpose() * R, y);
  velocity_ = integrate(va[0], va.tail(M - 1), dt);  // M values

  // Curvature and curvature rate from the heading displacements.
  VectorXd h(M);
  for (int i = 0; i < M; ++i) {
    h[i] = normalize_angle(reference[static_cast<std::size_t>(i) + 1].heading -
                           reference[static_cast<std::size_t>(i)].heading);
  }
  MatrixXd C = MatrixXd::Zero(M, M);
  for (int i = 0; i < M; ++i) {
    const double v = velocity_[static_cast<std::size_t>(i)];
    C(i, 0) = v * dt;
    for (int j = 1; j <= i; ++j) C(i, j) = v * dt * dt;
  }
  MatrixXd Q = p_.curvature_rate_penalty * MatrixXd::Identity(M, M);
  Q(0, 0) = 1e-10;  // NAVSIM's INITIAL_CURVATURE_PENALTY: the fit stays unique at zero speed
  const VectorXd kr = regularised_solution(C, Q, h);
  curvature_ = integrate(kr[0], kr.tail(M - 1), dt);
}

Command LqrTracker::command(std::size_t index, const EgoSimState& current) const {
  const EgoSimState& r = reference_.at(index);
  const double dx = current.x - r.x, dy = current.y - r.y;
  const double lateral_error = -dx * std::sin(r.heading) + dy * std::cos(r.heading);
  const double heading_error = normalize_angle(current.heading - r.heading);
  const double v0 = current.vx;

  const int H = p_.horizon;
  const std::size_t num = velocity_.size();
  const std::size_t ref_idx = std::min(index + static_cast<std::size_t>(H), num - 1);
  const double v_ref = velocity_[ref_idx];
  std::vector<double> kappa(static_cast<std::size_t>(H));
  for (int t = 0; t < H; ++t) {
    const std::size_t k = index + static_cast<std::size_t>(t);
    kappa[static_cast<std::size_t>(t)] = k < ref_idx ? curvature_[k] : curvature_[ref_idx];
  }

  Command cmd;
  if (v_ref <= p_.stopping_velocity && v0 <= p_.stopping_velocity) {
    cmd.acceleration = -p_.stopping_gain * (v0 - v_ref);
    cmd.steering_rate = 0.0;
    return cmd;
  }
  // Longitudinal: velocity_N = v0 + (N·dt)·a, one step.
  const double B = H * p_.dt;
  cmd.acceleration =
      -1.0 / (B * p_.q_longitudinal * B + p_.r_longitudinal) * B * p_.q_longitudinal * (v0 - v_ref);

  // Lateral: the linear time-varying system over the horizon, with the velocities the
  // longitudinal command gives.
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Eigen::Vector3d Bv = Eigen::Vector3d::Zero(), g = Eigen::Vector3d::Zero();
  const Eigen::Vector3d in(0, 0, p_.dt);
  for (int t = 0; t < H; ++t) {
    const double v = v0 + cmd.acceleration * p_.dt * t;
    Eigen::Matrix3d step = Eigen::Matrix3d::Identity();
    step(0, 1) = v * p_.dt;
    step(1, 2) = v * p_.dt / vehicle_.wheel_base;
    const Eigen::Vector3d affine(0, -v * kappa[static_cast<std::size_t>(t)] * p_.dt, 0);
    A = step * A;
    Bv = step * Bv + in;
    g = step * g + affine;
  }
  Eigen::Vector3d error =
      A * Eigen::Vector3d(lateral_error, heading_error, current.steering_angle) + g;
  error[1] = std::atan2(std::sin(error[1]), std::cos(error[1]));
  error[2] = std::atan2(std::sin(error[2]), std::cos(error[2]));
  const Eigen::Vector3d q(p_.q_lateral[0], p_.q_lateral[1], p_.q_lateral[2]);
  const Eigen::Vector3d btq = Bv.cwiseProduct(q);
  cmd.steering_rate = -(btq.dot(error)) / (btq.dot(Bv) + p_.r_lateral);
  return cmd;
}

}  // namespace gw::sim
