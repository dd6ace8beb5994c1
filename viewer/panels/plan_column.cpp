#include "panels/plan_column.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "panels/panel_common.hpp"

namespace gw::viewer {

PlanColumn column_of(const debug::Session& s, const ViewState& v, bool defaults) {
  PlanColumn c;
  c.plan = describe_shown_plan(s, defaults);
  if (!s.has_plan()) return c;
  c.has_plan = true;
  const model::Trace& tr = s.trace();
  const model::Decoded& d = tr.decoded;
  c.points = debug::plan_points(d, d.chosen_mode);
  char buf[160];
  std::snprintf(buf, sizeof buf, "mode %d (%.2f)", d.chosen_mode,
                d.plan_prob.size() > d.chosen_mode ? d.plan_prob(d.chosen_mode) : 0.0f);
  c.chosen = buf;
  if (const auto& m = s.plan_metrics()) {
    const int steps = static_cast<int>(m->l2.size());
    const int per_s = std::max(1, static_cast<int>(std::lround(1.0 / s.scene().period)));
    for (int k = per_s; k <= steps; k += per_s) {
      std::snprintf(buf, sizeof buf, "%s%.2f", c.l2.empty() ? "" : " ", metrics::l2_up_to(*m, k));
      c.l2 += buf;
    }
    if (c.l2.empty()) c.l2 = "-";
  } else {
    c.l2 = "no ground truth";
  }
  const auto& hits = s.plan_collisions();
  const auto first =
      std::find_if(hits.begin(), hits.end(), [](const auto& h) { return h.counted; });
  if (first == hits.end()) {
    c.collisions = "none";
  } else {
    std::snprintf(buf, sizeof buf, "%s #%lld at %.1f s",
                  std::string(to_string(first->agent_class)).c_str(),
                  static_cast<long long>(first->agent_id), first->time_s);
    c.collisions = buf;
  }
  const auto& sel = tr.selection;
  c.neighbours = numbered("", sel.selected()) + numbered(" of K ", sel.index.size());
  const int heads = s.heads();
  if (heads > 0 && tr.ecig_attn.size() > 0) {
    const nn::Mat attn = tr.ecig_attn_mean(heads);
    std::vector<std::pair<float, std::int64_t>> top;
    for (Eigen::Index j = 0; j < attn.cols() && j < static_cast<Eigen::Index>(sel.index.size());
         ++j) {
      const int row = sel.index[static_cast<std::size_t>(j)];
      if (row >= 0 && row < s.inputs().agents())
        top.push_back({attn.col(j).mean(), s.inputs().agent_ids[static_cast<std::size_t>(row)]});
    }
    std::sort(top.rbegin(), top.rend());
    for (std::size_t i = 0; i < top.size() && i < 3; ++i) {
      std::snprintf(buf, sizeof buf, "%s#%lld %.2f", i ? ", " : "",
                    static_cast<long long>(top[i].second), top[i].first);
      c.attention += buf;
    }
  }
  if (c.attention.empty()) c.attention = "not given";
  const int row = v.selected_agent ? input_row(s, *v.selected_agent) : -1;
  if (row >= 0 && row < d.alpha.rows()) {
    c.alpha = agent_label(*v.selected_agent) + ":";
    for (Eigen::Index m = 0; m < d.alpha.cols(); ++m) {
      std::snprintf(buf, sizeof buf, " %.2f", d.alpha(row, m));
      c.alpha += buf;
    }
  } else if (d.alpha.size() > 0) {
    c.alpha = "(inspect an agent)";
  } else {
    c.alpha = "not given";
  }
  if (!v.deterministic) {
    std::snprintf(buf, sizeof buf, "%.2f ms", s.shown_replan_ms());
    c.time = buf;
  }
  return c;
}

std::vector<std::string> caption_of(const PlanColumn& c) {
  std::vector<std::string> out{c.plan};
  if (!c.has_plan) return out;
  out.push_back(c.chosen + "   L2 " + c.l2 + " m   collision: " + c.collisions);
  out.push_back("top attention " + c.attention + "   alpha " + c.alpha);
  return out;
}

}  // namespace gw::viewer
