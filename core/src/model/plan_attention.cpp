#include "gw/model/plan_attention.hpp"

namespace gw::model {

nn::Mat plan_attention_by_slot(const nn::Mat& a, int heads, int head,
                               const NeighbourSelection& selection, int agents) {
  if (a.size() == 0 || heads <= 0 || agents <= 0 || a.rows() % heads != 0) return {};
  const Eigen::Index queries = a.rows() / heads;
  const Eigen::Index modes = (a.cols() - 1) / agents;
  if (modes * agents + 1 != a.cols()) return {};
  const Eigen::Index K = static_cast<Eigen::Index>(selection.index.size());
  nn::Mat out = nn::Mat::Zero(queries, K + 1);
  for (int h = 0; h < heads; ++h) {
    if (head >= 0 && h != head) continue;
    for (Eigen::Index q = 0; q < queries; ++q) {
      const Eigen::Index row = h * queries + q;
      for (Eigen::Index j = 0; j < K; ++j) {
        const int agent = selection.index[static_cast<std::size_t>(j)];
        if (agent < 0 || agent >= agents || !selection.mask[static_cast<std::size_t>(j)]) continue;
        out(q, j) += a.row(row).segment(agent * modes, modes).sum();
      }
      out(q, K) += a(row, a.cols() - 1);
    }
  }
  if (head < 0) out /= static_cast<float>(heads);
  return out;
}

}  // namespace gw::model
