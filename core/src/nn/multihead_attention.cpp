#include "gw/nn/multihead_attention.hpp"

#include <cmath>
#include <limits>

#include "gw/nn/activations.hpp"

namespace gw::nn {

void MultiheadAttention::forward(const MatRef& query, const MatRef& kv,
                                 const std::vector<char>& key_valid, Scratch& s, Mat& out,
                                 Mat* weights) const {
  const Eigen::Index C = dim(), nq = query.rows(), nk = kv.rows();
  const Eigen::Index d = C / heads;
  ensure(s.q, nq, C);
  ensure(s.k, nk, C);
  ensure(s.v, nk, C);
  multiply_streamed(query, in_proj_weight_t.middleCols(0, C), s.q);
  s.q.rowwise() += in_proj_bias.segment(0, C);
  multiply_streamed(kv, in_proj_weight_t.middleCols(C, C), s.k);
  s.k.rowwise() += in_proj_bias.segment(C, C);
  multiply_streamed(kv, in_proj_weight_t.middleCols(2 * C, C), s.v);
  s.v.rowwise() += in_proj_bias.segment(2 * C, C);
  // torch divides q by sqrt(head_dim) before the product.
  s.q /= static_cast<float>(std::sqrt(static_cast<double>(d)));
  ensure(s.scores, nq, nk);
  ensure(s.context, nq, C);
  if (weights) ensure(*weights, heads * nq, nk);
  constexpr float kMasked = -std::numeric_limits<float>::infinity();
  for (int h = 0; h < heads; ++h) {
    s.scores.noalias() = s.q.middleCols(h * d, d) * s.k.middleCols(h * d, d).transpose();
    for (Eigen::Index j = 0; j < nk; ++j) {
      if (!key_valid[static_cast<std::size_t>(j)]) s.scores.col(j).setConstant(kMasked);
    }
    softmax_rows(s.scores);
    if (weights) weights->middleRows(h * nq, nq) = s.scores;
    s.context.middleCols(h * d, d).noalias() = s.scores * s.v.middleCols(h * d, d);
  }
  out_proj.forward(s.context, out);
}

}  // namespace gw::nn
