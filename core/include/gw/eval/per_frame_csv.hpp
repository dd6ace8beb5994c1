#pragma once

#include <string>
#include <vector>

#include "gw/eval/frame_result.hpp"

namespace gw::eval {

// One line per result: scene, frame, timestamp, method, settings, L2 and collision at 1..6 s
// (empty past the plan or where the frame is not scored), the collision partner (id, class,
// step), the chosen mode, its confidence and the replan time in ms. Scores and confidences are
// written in the shortest form that reads back to the same double, so that tables recomputed
// from the file (eval merge) equal the run's own, bit for bit.
std::string per_frame_csv(const std::vector<FrameResult>& rows);

// The columns of per_frame_csv, in order.
std::vector<std::string> per_frame_columns();

// Reads what per_frame_csv wrote. Throws LoadError naming `source`, the line and the column.
std::vector<FrameResult> read_per_frame_csv(const std::string& text, const std::string& source);

// The file at `path`, read_per_frame_csv; LoadError when it cannot be read.
std::vector<FrameResult> load_per_frame_csv(const std::string& path);

}  // namespace gw::eval
