#include "gw/model/encoders.hpp"

#include <limits>

namespace gw::model {

void scale_states(const nn::MatRef& states, nn::Mat& out) {
  nn::ensure(out, states.rows(), states.cols());
  for (Eigen::Index c = 0; c < states.cols(); ++c) {
    const int field = static_cast<int>(c % kStateDim);
    const float scale = field < 2 ? kInvPosScale : (field == 4 || field == 5 ? kInvVelScale : 1.0f);
    out.col(c) = states.col(c) * scale;
  }
}

void Encoders::run(const ModelInputs& in, EncodedFrame& out) {
  const Architecture& a = w_->config.arch;
  const int N = in.agents(), C = a.C, L = a.L, hist = L * kStateDim;
  nn::ensure(input_, N, hist + kNumClasses + 2);
  nn::Mat scaled;
  scale_states(in.agent_hist, scaled);
  input_.leftCols(hist) = scaled;
  input_.middleCols(hist, kNumClasses).setZero();
  for (int i = 0; i < N; ++i) input_(i, hist + in.agent_class[static_cast<std::size_t>(i)]) = 1.0f;
  input_.rightCols(2) = in.agent_size * kSizeScale;
  w_->agent_encoder.forward(input_, hidden_, out.f);

  nn::Mat ego_scaled;
  scale_states(in.ego_hist, ego_scaled);
  ego_in_ = Eigen::Map<const nn::Mat>(ego_scaled.data(), 1, hist);
  w_->ego_encoder.forward(ego_in_, hidden_, ego_out_);
  out.f_ego = ego_out_.row(0);

  nn::ensure(out.q_ego, a.M_ego, C);
  for (int m = 0; m < a.M_ego; ++m) {
    out.q_ego.row(m) =
        (out.f_ego + w_->plan_queries.row(m)) + w_->command_embedding.row(in.command);
  }
  nn::ensure(out.q_motion, N * a.M, C);
  for (int n = 0; n < N; ++n) {
    for (int m = 0; m < a.M; ++m)
      out.q_motion.row(n * a.M + m) = out.f.row(n) + w_->mode_queries.row(m);
  }
  out.q_motion_is_f_plus_mode = true;

  const int P = in.map_elements(), Pp = a.map_points;
  nn::ensure(points_, P * Pp, a.map_input_width());
  points_.setZero();
  for (int p = 0; p < P; ++p) {
    const int signal = a.map_signals ? in.map_signal[static_cast<std::size_t>(p)] : 0;
    for (int j = 0; j < Pp; ++j) {
      const int r = p * Pp + j;
      points_(r, 0) = in.map_pts(p, 2 * j) * kInvPosScale;
      points_(r, 1) = in.map_pts(p, 2 * j + 1) * kInvPosScale;
      points_(r, 2 + in.map_type[static_cast<std::size_t>(p)]) = 1.0f;
      if (signal > 0) points_(r, 2 + kNumMapTypes + signal - 1) = 1.0f;
    }
  }
  w_->map_encoder.forward(points_, hidden_, point_features_);
  nn::ensure(out.map_elements, P, C);
  for (int p = 0; p < P; ++p)
    out.map_elements.row(p) = point_features_.middleRows(p * Pp, Pp).colwise().maxCoeff();
  nn::ensure(out.map_pooled, C);
  if (P == 0) {
    out.map_pooled.setZero();
  } else {
    out.map_pooled = out.map_elements.colwise().sum() / static_cast<float>(P);
  }
}

}  // namespace gw::model
