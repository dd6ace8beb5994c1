#include "panels/attention_panel.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "gw/model/plan_attention.hpp"
#include "panels/panel_common.hpp"
#include "theme.hpp"

namespace gw::viewer {

namespace {

std::string slot_label(const debug::Session& s, int slot) {
  const auto& sel = s.trace().selection;
  const int row = sel.index[static_cast<std::size_t>(slot)];
  if (!sel.mask[static_cast<std::size_t>(slot)]) return "pad";
  if (row < 0) return "ego";
  return agent_label(s.inputs().agent_ids[static_cast<std::size_t>(row)]);
}

// One heatmap: rows x cols values in [0, 1] (scaled by `top`), with labels; returns the hovered
// row (or -1) for linking.
int heatmap(const char* id, const std::vector<std::vector<float>>& values,
            const std::vector<std::string>& row_labels, const std::vector<std::string>& col_labels,
            const std::vector<char>& col_valid, int highlighted_row) {
  const int rows = static_cast<int>(values.size());
  const int cols = rows ? static_cast<int>(values[0].size()) : 0;
  if (rows == 0 || cols == 0) return -1;
  const float u = ui_scale(), line = ImGui::GetTextLineHeight();
  float row_label_w = 0, col_label_w = 0;
  for (const auto& l : row_labels)
    row_label_w = std::max(row_label_w, ImGui::CalcTextSize(l.c_str()).x);
  for (const auto& l : col_labels)
    col_label_w = std::max(col_label_w, ImGui::CalcTextSize(l.c_str()).x);
  const float label_w = row_label_w + 6 * u;
  const float avail = ImGui::GetContentRegionAvail().x - label_w;
  const float cell_w = std::clamp(avail / cols, 10.0f * u, 48.0f * u);
  const float cell_h = std::clamp(cell_w * 0.6f, 14.0f * u, 22.0f * u);
  // Many slots (K = 16, 32): the column labels take turns on up to four rows, so each has the
  // width of that many cells; the hover read-out names any cell's agent.
  int stagger = 1;
  while (col_label_w + 3 * u > cell_w * static_cast<float>(stagger) && stagger < 4) ++stagger;
  const float label_h = line * static_cast<float>(stagger) + 2 * u;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGui::InvisibleButton(id, ImVec2(label_w + cols * cell_w, label_h + rows * cell_h));
  const bool hovered = ImGui::IsItemHovered();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  float top = 1e-6f;
  for (const auto& r : values) top = std::max(top, *std::max_element(r.begin(), r.end()));
  int hovered_row = -1;
  for (int c = 0; c < cols; ++c) {
    const float x = origin.x + label_w + c * cell_w;
    const float y = origin.y + line * static_cast<float>(c % stagger);
    dl->PushClipRect(ImVec2(x, origin.y),
                     ImVec2(x + cell_w * static_cast<float>(stagger), origin.y + label_h), true);
    dl->AddText(ImVec2(x + 2 * u, y), IM_COL32(200, 200, 200, 255),
                col_labels[static_cast<std::size_t>(c)].c_str());
    dl->PopClipRect();
    if (stagger > 1) {
      dl->AddLine(ImVec2(x + 0.5f * cell_w, y + line),
                  ImVec2(x + 0.5f * cell_w, origin.y + label_h), IM_COL32(90, 92, 100, 255));
    }
    if (hovered && mouse.y < origin.y + label_h && mouse.x >= x && mouse.x < x + cell_w)
      ImGui::SetTooltip("%s", col_labels[static_cast<std::size_t>(c)].c_str());
  }
  for (int r = 0; r < rows; ++r) {
    const float y = origin.y + label_h + r * cell_h;
    const ImU32 lc =
        r == highlighted_row ? IM_COL32(255, 240, 80, 255) : IM_COL32(200, 200, 200, 255);
    dl->AddText(ImVec2(origin.x, y + 0.5f * (cell_h - line)), lc,
                row_labels[static_cast<std::size_t>(r)].c_str());
    for (int c = 0; c < cols; ++c) {
      const ImVec2 a(origin.x + label_w + c * cell_w, y), b(a.x + cell_w - 1, a.y + cell_h - 1);
      const float val = values[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (!col_valid[static_cast<std::size_t>(c)]) {
        dl->AddRectFilled(a, b, IM_COL32(45, 45, 50, 255));
        dl->AddLine(a, b, IM_COL32(80, 80, 85, 255));
      } else {
        dl->AddRectFilled(a, b, to_imu32(sequential(val / top)));
      }
      if (hovered && mouse.x >= a.x && mouse.x < b.x && mouse.y >= a.y && mouse.y < b.y) {
        hovered_row = r;
        ImGui::BeginTooltip();
        ImGui::Text("%s -> %s: %.4f", row_labels[static_cast<std::size_t>(r)].c_str(),
                    col_labels[static_cast<std::size_t>(c)].c_str(), val);
        ImGui::EndTooltip();
      }
    }
    if (r == highlighted_row) {
      dl->AddRect(ImVec2(origin.x + label_w, y),
                  ImVec2(origin.x + label_w + cols * cell_w, y + cell_h),
                  IM_COL32(255, 240, 80, 255), 0, 0, 2);
    }
  }
  return hovered_row;
}

// With plan_attends_motion: each plan query over the neighbours' alpha-weighted motion modes and
// W_ego, at the shown flow time.
void plan_motion_heatmap(const debug::Session& s, const ViewState& v, std::vector<std::string> cols,
                         std::vector<char> valid) {
  const nn::Mat by_slot =
      model::plan_attention_by_slot(s.decoded_at_flow_t().plan_motion_attn, s.heads(),
                                    v.attention_head, s.trace().selection, s.inputs().agents());
  if (by_slot.size() == 0) return;
  const auto& sel = s.trace().selection;
  for (std::size_t j = 0; j < valid.size(); ++j) valid[j] = valid[j] && sel.index[j] >= 0;
  cols.push_back("W_ego");
  valid.push_back(1);
  std::vector<std::string> rows;
  std::vector<std::vector<float>> values;
  for (Eigen::Index q = 0; q < by_slot.rows(); ++q) {
    rows.push_back(numbered("q", static_cast<int>(q)));
    values.emplace_back(by_slot.row(q).begin(), by_slot.row(q).end());
  }
  ImGui::Spacing();
  ImGui::TextDisabled("plans -> neighbours' alpha-weighted modes, W_ego");
  heatmap("plan_motion", values, rows, cols, valid, v.attention_query);
}

}  // namespace

void draw_attention_panel(debug::Session& s, ViewState& v) {
  const auto& tr = s.trace();
  const int heads = s.heads();
  if (heads == 0 || tr.ecig_attn.cols() == 0) {
    explain_missing_output(s, "attention",
                           "record recorded.attention [M_ego, N] or recorded.neighbours with "
                           "recorded.attention_heads",
                           "its reply has no neighbours and ecig_attn");
    return;
  }
  const int q_count = static_cast<int>(tr.ecig_attn.rows()) / heads;
  const int K = static_cast<int>(tr.ecig_attn.cols());

  std::string head_items = "mean over heads";
  head_items.push_back('\0');
  for (int h = 0; h < heads; ++h) {
    head_items += numbered("head ", h);
    head_items.push_back('\0');
  }
  int head_choice = v.attention_head + 1;
  ImGui::SetNextItemWidth(140 * ui_scale());
  if (ImGui::Combo("##head", &head_choice, head_items.c_str())) v.attention_head = head_choice - 1;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140 * ui_scale());
  std::string query_items = "all ego queries";
  query_items.push_back('\0');
  for (int q = 0; q < q_count; ++q) {
    query_items += numbered("query ", q);
    query_items.push_back('\0');
  }
  int query_choice = v.attention_query + 1;
  if (ImGui::Combo("##query", &query_choice, query_items.c_str())) {
    v.attention_query = query_choice - 1;
  }

  std::vector<std::string> cols, rows;
  std::vector<char> valid;
  for (int j = 0; j < K; ++j) {
    cols.push_back(slot_label(s, j));
    valid.push_back(tr.selection.mask[static_cast<std::size_t>(j)]);
  }
  std::vector<std::vector<float>> values;
  for (int q = 0; q < q_count; ++q) {
    rows.push_back(numbered("q", q));
    std::vector<float> r(static_cast<std::size_t>(K), 0.0f);
    for (int h = 0; h < heads; ++h) {
      if (v.attention_head >= 0 && h != v.attention_head) continue;
      for (int j = 0; j < K; ++j)
        r[static_cast<std::size_t>(j)] += tr.ecig_attn(h * q_count + q, j);
    }
    const float n = v.attention_head >= 0 ? 1.0f : static_cast<float>(heads);
    for (float& x : r) x /= n;
    values.push_back(std::move(r));
  }
  ImGui::TextDisabled("ego query -> neighbour (Q_ego x F_nbr), rows sum to 1");
  heatmap("ecig", values, rows, cols, valid, v.attention_query);

  // c_int: s_t attends to the M_ego queries and the K neighbours.
  std::vector<std::string> int_cols, int_rows;
  std::vector<char> int_valid;
  for (int q = 0; q < q_count; ++q) {
    int_cols.push_back(numbered("q", q));
    int_valid.push_back(1);
  }
  for (int j = 0; j < K; ++j) {
    int_cols.push_back(cols[static_cast<std::size_t>(j)]);
    int_valid.push_back(valid[static_cast<std::size_t>(j)]);
  }
  std::vector<std::vector<float>> int_values;
  for (int h = 0; h < heads; ++h) {
    if (v.attention_head >= 0 && h != v.attention_head) continue;
    int_rows.push_back(numbered("h", h));
    std::vector<float> r(static_cast<std::size_t>(tr.int_attn.cols()));
    for (Eigen::Index j = 0; j < tr.int_attn.cols(); ++j)
      r[static_cast<std::size_t>(j)] = tr.int_attn(h, j);
    int_values.push_back(std::move(r));
  }
  ImGui::Spacing();
  ImGui::TextDisabled("c_int: world state s_t -> queries and neighbours");
  heatmap("cint", int_values, int_rows, int_cols, int_valid, -1);
  plan_motion_heatmap(s, v, cols, valid);
}

}  // namespace gw::viewer
