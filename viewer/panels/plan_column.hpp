#pragma once

#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// One side of the comparison, read off the session's shown plan (the other side's after
// Session::show_other): the rows of the aligned table.
struct PlanColumn {
  std::string plan, chosen, l2, collisions, neighbours, attention, alpha, time;
  std::vector<Point2> points;
  bool has_plan = false;
};

PlanColumn column_of(const debug::Session& s, const ViewState& v, bool defaults);
// The column as the few lines the split view writes over its picture.
std::vector<std::string> caption_of(const PlanColumn& c);

}  // namespace gw::viewer
