#include "panels/world_state_panel.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "panels/panel_common.hpp"
#include "plot.hpp"

namespace gw::viewer {

namespace {

struct Node {
  int row;
  std::string label;
  Rgba colour;
};

std::vector<Node> active_nodes(const debug::Session& s) {
  const auto& tr = s.trace();
  const auto& ids = s.inputs().agent_ids;
  std::vector<Node> nodes;
  int n = 0;
  for (std::size_t i = 0; i < tr.row_mask.size(); ++i) {
    if (!tr.row_mask[i]) continue;
    if (i + 1 == tr.row_mask.size()) {
      nodes.push_back({static_cast<int>(i), "ego", palette::kEgo});
    } else {
      nodes.push_back(
          {static_cast<int>(i), agent_label(ids[i]), heat(0.15f + 0.85f * (n % 6) / 5.0f)});
      ++n;
    }
  }
  return nodes;
}

// W(t), piecewise linear through the solver states, row r only.
Eigen::VectorXf w_row_at(const model::Trace& tr, int r, float t) {
  const int S = static_cast<int>(tr.w_steps.size()) - 1;
  const float x = std::clamp(t, 0.0f, 1.0f) * S;
  const int k = std::min(static_cast<int>(x), S - 1);
  const float u = x - k;
  return (1 - u) * tr.w_steps[static_cast<std::size_t>(k)].row(r).transpose() +
         u * tr.w_steps[static_cast<std::size_t>(k + 1)].row(r).transpose();
}

void displacement_plot(debug::Session& s, const std::vector<Node>& nodes, ImVec2 size) {
  const auto& tr = s.trace();
  constexpr int kSamples = 48;
  std::vector<PlotSeries> curves;
  for (const Node& n : nodes) {
    const Eigen::VectorXf w0 = tr.w_steps.front().row(n.row).transpose();
    PlotSeries c{n.label, {}, {}, n.colour, 1.5f};
    for (int i = 0; i <= kSamples; ++i) {
      const float t = static_cast<float>(i) / kSamples;
      c.x.push_back(t);
      c.y.push_back((w_row_at(tr, n.row, t) - w0).norm());
    }
    curves.push_back(std::move(c));
  }
  PlotAxes axes{"flow time t",
                numbered("||W(t) - W_cur||, S = ", static_cast<long long>(tr.w_steps.size()) - 1)};
  axes.cursor_x = s.flow_t();
  axes.x_min = 0;
  axes.x_max = 1;
  if (const auto t = draw_plot("wnorm", size, axes, curves))
    s.set_flow_t(std::clamp(static_cast<float>(*t), 0.0f, 1.0f));
}

// Principal axes of every active node's states (solver steps and target), computed once per
// replan: the eigen-decomposition is the panel's only costly part and W changes only on replans.
struct Projection {
  const debug::Session* session = nullptr;
  int replans = -1;
  const void* data = nullptr;
  Eigen::VectorXf mean, e1, e2;
  Eigen::Vector2f lo, hi;
  float explained = 0;
};

const Projection& projection_for(const debug::Session& s, const std::vector<Node>& nodes) {
  static Projection p;
  const auto& tr = s.trace();
  // A recording or a planner's answer changes without a replan of the model.
  const void* data = tr.w_steps.front().data();
  if (p.session == &s && p.replans == s.replans() && p.data == data) return p;
  const Eigen::Index C = tr.w_cur.cols();
  std::vector<Eigen::VectorXf> samples;
  for (const Node& n : nodes) {
    for (const auto& w : tr.w_steps) samples.push_back(w.row(n.row).transpose());
    if (tr.w_tgt.rows() > n.row) samples.push_back(tr.w_tgt.row(n.row).transpose());
  }
  p.mean = Eigen::VectorXf::Zero(C);
  for (const auto& x : samples) p.mean += x;
  p.mean /= static_cast<float>(std::max<std::size_t>(samples.size(), 1));
  Eigen::MatrixXf cov = Eigen::MatrixXf::Zero(C, C);
  for (const auto& x : samples) cov += (x - p.mean) * (x - p.mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> eig(cov);
  p.e1 = eig.eigenvectors().col(C - 1);
  p.e2 = eig.eigenvectors().col(C - 2);
  const float total = eig.eigenvalues().sum();
  p.explained =
      total > 0 ? 100.0f * (eig.eigenvalues()(C - 1) + eig.eigenvalues()(C - 2)) / total : 0.0f;
  p.lo = Eigen::Vector2f(1e30f, 1e30f);
  p.hi = Eigen::Vector2f(-1e30f, -1e30f);
  for (const auto& x : samples) {
    const Eigen::Vector2f q((x - p.mean).dot(p.e1), (x - p.mean).dot(p.e2));
    p.lo = p.lo.cwiseMin(q);
    p.hi = p.hi.cwiseMax(q);
  }
  p.session = &s;
  p.replans = s.replans();
  p.data = data;
  return p;
}

void projection_plot(const debug::Session& s, const std::vector<Node>& nodes, ImVec2 size) {
  const auto& tr = s.trace();
  const Projection& pr = projection_for(s, nodes);
  auto project = [&](const Eigen::VectorXf& x) {
    return Eigen::Vector2f((x - pr.mean).dot(pr.e1), (x - pr.mean).dot(pr.e2));
  };
  // Each node's path through the solver states, its target (x) and where it is at flow time t.
  std::vector<PlotSeries> series;
  for (const Node& n : nodes) {
    PlotSeries path{n.label + " W(t_k)", {}, {}, n.colour, 1.5f};
    for (const auto& w : tr.w_steps) {
      const Eigen::Vector2f p = project(w.row(n.row).transpose());
      path.x.push_back(p.x());
      path.y.push_back(p.y());
    }
    series.push_back(std::move(path));
    if (tr.w_tgt.rows() > n.row) {
      const Eigen::Vector2f p = project(tr.w_tgt.row(n.row).transpose());
      PlotSeries target{n.label + " W_tgt", {p.x()}, {p.y()}, n.colour.with_alpha(0.6f), 1.0f};
      target.markers_only = true;
      series.push_back(std::move(target));
    }
    const Eigen::Vector2f now = project(w_row_at(tr, n.row, s.flow_t()));
    PlotSeries here{"W(t)", {now.x()}, {now.y()}, n.colour, 2.5f};
    here.markers_only = true;
    here.point_labels = {n.label};
    series.push_back(std::move(here));
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "PC2 (PC1+PC2: %.0f%% of variance)", pr.explained);
  draw_plot("pca", size, {"PC1 of W", buf}, series);
}

}  // namespace

void draw_world_state_panel(debug::Session& s, ViewState& v) {
  (void)v;
  const auto& tr = s.trace();
  if (tr.w_steps.size() < 2 || tr.w_steps.front().cols() < 2) {
    explain_missing_output(s, "world states W over flow time",
                           "record recorded.world_state [S + 1, N + 1, C]",
                           "its reply has no w_steps");
    return;
  }
  const std::vector<Node> nodes = active_nodes(s);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float w = 0.5f * (avail.x - ImGui::GetStyle().ItemSpacing.x);
  displacement_plot(s, nodes, ImVec2(w, avail.y));
  ImGui::SameLine();
  projection_plot(s, nodes, ImVec2(w, avail.y));
}

}  // namespace gw::viewer
