#include "panels/world_state_panel.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "panels/panel_common.hpp"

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

void frame_box(ImDrawList* dl, ImVec2 a, ImVec2 b) {
  dl->AddRectFilled(a, b, IM_COL32(24, 26, 30, 255));
  dl->AddRect(a, b, IM_COL32(70, 72, 78, 255));
}

void displacement_plot(debug::Session& s, const std::vector<Node>& nodes, ImVec2 size) {
  const auto& tr = s.trace();
  constexpr int kSamples = 48;
  std::vector<std::vector<float>> curves;
  float top = 1e-6f;
  for (const Node& n : nodes) {
    const Eigen::VectorXf w0 = tr.w_steps.front().row(n.row).transpose();
    std::vector<float> c;
    for (int i = 0; i <= kSamples; ++i) {
      c.push_back((w_row_at(tr, n.row, float(i) / kSamples) - w0).norm());
      top = std::max(top, c.back());
    }
    curves.push_back(std::move(c));
  }
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const ImVec2 b(a.x + size.x, a.y + size.y);
  ImGui::InvisibleButton("wnorm", size);
  if (ImGui::IsItemActive()) {
    s.set_flow_t(std::clamp((ImGui::GetIO().MousePos.x - a.x) / size.x, 0.0f, 1.0f));
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  frame_box(dl, a, b);
  const float pad = 6;
  auto px = [&](float t, float val) {
    return ImVec2(a.x + pad + t * (size.x - 2 * pad),
                  b.y - pad - val / top * (size.y - 2 * pad - 14));
  };
  const int S = static_cast<int>(tr.w_steps.size()) - 1;
  for (int k = 0; k <= S; ++k) {
    const ImVec2 p = px(float(k) / S, 0);
    dl->AddLine(ImVec2(p.x, a.y + 14), ImVec2(p.x, b.y - pad), IM_COL32(60, 62, 68, 255));
  }
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    std::vector<ImVec2> pts;
    for (int i = 0; i <= kSamples; ++i)
      pts.push_back(px(float(i) / kSamples, curves[n][static_cast<std::size_t>(i)]));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), to_imu32(nodes[n].colour), 0, 1.5f);
  }
  const ImVec2 m = px(s.flow_t(), 0);
  dl->AddLine(ImVec2(m.x, a.y + 14), ImVec2(m.x, b.y - pad), IM_COL32(255, 240, 80, 255), 2);
  char buf[96];
  std::snprintf(buf, sizeof buf, "||W(t) - W_cur||   max %.3g   t = %.2f   S = %d", top, s.flow_t(),
                S);
  dl->AddText(ImVec2(a.x + pad, a.y + 1), IM_COL32(200, 200, 200, 255), buf);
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
  const Eigen::Vector2f lo = pr.lo, hi = pr.hi;
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const ImVec2 b(a.x + size.x, a.y + size.y);
  ImGui::Dummy(size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  frame_box(dl, a, b);
  const float pad = 12;
  const float span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-6f});
  const float scale = std::min(size.x - 2 * pad, size.y - 2 * pad - 14) / span;
  const Eigen::Vector2f mid = 0.5f * (lo + hi);
  auto px = [&](const Eigen::Vector2f& p) {
    return ImVec2(a.x + 0.5f * size.x + (p.x() - mid.x()) * scale,
                  a.y + 7 + 0.5f * size.y - (p.y() - mid.y()) * scale);
  };
  for (const Node& n : nodes) {
    const ImU32 col = to_imu32(n.colour);
    std::vector<ImVec2> pts;
    for (const auto& w : tr.w_steps) pts.push_back(px(project(w.row(n.row).transpose())));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col, 0, 1.5f);
    for (const ImVec2& p : pts) dl->AddCircle(p, 2.5f, col);
    if (tr.w_tgt.rows() > n.row) {
      const ImVec2 t = px(project(tr.w_tgt.row(n.row).transpose()));
      dl->AddLine(ImVec2(t.x - 3, t.y - 3), ImVec2(t.x + 3, t.y + 3), col);
      dl->AddLine(ImVec2(t.x - 3, t.y + 3), ImVec2(t.x + 3, t.y - 3), col);
    }
    const ImVec2 now = px(project(w_row_at(tr, n.row, s.flow_t())));
    dl->AddCircleFilled(now, 4, col);
    dl->AddText(ImVec2(now.x + 5, now.y - 6), col, n.label.c_str());
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "PCA of W: PC1+PC2 %.0f%% of variance%s", pr.explained,
                tr.w_tgt.rows() > 0 ? "; x = W_tgt" : "");
  dl->AddText(ImVec2(a.x + 4, a.y + 1), IM_COL32(200, 200, 200, 255), buf);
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
