#include "panels/importance_panel.hpp"

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "panels/panel_common.hpp"
#include "render/scene_renderer.hpp"

namespace gw::viewer {

namespace {

const char* role_name(debug::AgentFrameRole r) {
  switch (r) {
    case debug::AgentFrameRole::Neighbour:
      return "nbr";
    case debug::AgentFrameRole::Trimmed:
      return "cand";
    case debug::AgentFrameRole::Excluded:
      return "excl";
    default:
      return "";
  }
}

// The role column sorts excluded agents first, then neighbours, trimmed candidates, the rest.
double role_rank(debug::AgentFrameRole r) {
  switch (r) {
    case debug::AgentFrameRole::Neighbour:
      return 2;
    case debug::AgentFrameRole::Trimmed:
      return 1;
    case debug::AgentFrameRole::Excluded:
      return 3;
    default:
      return 0;
  }
}

}  // namespace

void draw_importance_panel(debug::Session& s, ViewState& v) {
  const auto& d = s.decoded_at_flow_t();
  const auto& in = s.inputs();
  const auto& sel = s.trace().selection;
  const int N = in.agents(), M = static_cast<int>(d.alpha.cols());
  if (d.alpha.rows() != N || M == 0) {
    explain_missing_output(s, "importance alpha", "record recorded.alpha [N, M]",
                           "its reply has no alpha");
    return;
  }
  ImGui::TextDisabled("alpha per agent and mode at flow t = %.2f; rows: nbr = selected neighbour",
                      s.flow_t());
  const int columns = 4 + M + 1;
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("alpha", columns, flags)) {
    return;
  }
  ImGui::TableSetupScrollFreeze(1, 1);
  ImGui::TableSetupColumn("agent", ImGuiTableColumnFlags_DefaultSort);
  ImGui::TableSetupColumn("class");
  ImGui::TableSetupColumn("dist");
  ImGui::TableSetupColumn("role");
  for (int m = 0; m < M; ++m) ImGui::TableSetupColumn((numbered("m", m)).c_str());
  ImGui::TableSetupColumn("max");
  ImGui::TableHeadersRow();

  const std::vector<debug::AgentFrameRole> roles = s.agent_roles();
  auto role_of = [&](std::size_t i) {
    return i < roles.size() ? roles[i] : debug::AgentFrameRole::NotNeighbour;
  };
  std::vector<int> order(static_cast<std::size_t>(N));
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int i, int col) -> double {
    const auto ui = static_cast<std::size_t>(i);
    if (col == 0) return static_cast<double>(in.agent_ids[ui]);
    if (col == 1) return in.agent_class[ui];
    if (col == 2) return sel.distance[ui];
    if (col == 3) return -role_rank(role_of(ui));
    if (col < 4 + M) return d.alpha(i, col - 4);
    return d.alpha.row(i).maxCoeff();
  };
  if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount) {
    const ImGuiTableColumnSortSpecs& sp = specs->Specs[0];
    const bool asc = sp.SortDirection == ImGuiSortDirection_Ascending;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const double ka = key(a, sp.ColumnIndex), kb = key(b, sp.ColumnIndex);
      return asc ? ka < kb : ka > kb;
    });
  }
  const Frame& f = s.current_frame();
  ImGuiListClipper clipper;
  clipper.Begin(N);
  while (clipper.Step()) {
    for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
      const int i = order[static_cast<std::size_t>(r)];
      const std::int64_t id = in.agent_ids[static_cast<std::size_t>(i)];
      const debug::AgentFrameRole role = role_of(static_cast<std::size_t>(i));
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      const bool is_selected = v.selected_agent && *v.selected_agent == id;
      if (ImGui::Selectable(agent_label(id).c_str(), is_selected,
                            ImGuiSelectableFlags_SpanAllColumns)) {
        v.selected_agent = id;
      }
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(
          std::string(to_string(f.agents[static_cast<std::size_t>(i)].cls)).c_str());
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.1f", sel.distance[static_cast<std::size_t>(i)]);
      ImGui::TableSetColumnIndex(3);
      ImGui::TextUnformatted(role_name(role));
      for (int m = 0; m < M; ++m) {
        ImGui::TableSetColumnIndex(4 + m);
        const float a = d.alpha(i, m);
        ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, to_imu32(sequential(a).with_alpha(0.7f)));
        ImGui::Text("%.2f", a);
      }
      ImGui::TableSetColumnIndex(4 + M);
      ImGui::Text("%.2f", d.alpha.row(i).maxCoeff());
    }
  }
  ImGui::EndTable();
}

}  // namespace gw::viewer
