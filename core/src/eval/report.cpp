#include "gw/eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "gw/load_error.hpp"

namespace gw::eval {

namespace {

std::string num(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string csv_field(const std::string& raw) {
  // Names come from files and planners: no terminal escapes or line breaks reach the CSV.
  const std::string s = printable(raw, raw.size() + 1);
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_table(const std::vector<EvalRow>& rows) {
  std::ostringstream out;
  out << "method,scenes,frames";
  for (int h = 1; h <= 6; ++h) out << ",l2_" << h << "s";
  out << ",l2_avg";
  for (int h = 1; h <= 6; ++h) out << ",col_" << h << "s";
  out << ",col_avg,replan_ms";
  for (const char* kind : {"col_moving_", "col_static_"}) {
    for (int h = 1; h <= 6; ++h) out << "," << kind << h << "s";
    out << "," << kind << "avg";
  }
  // The driving-score columns only when a row was scored (--score navsim).
  const bool scored =
      std::any_of(rows.begin(), rows.end(), [](const EvalRow& r) { return r.driving; });
  if (scored) {
    for (int i = 0; i < score::kSubScores; ++i)
      out << "," << score::column_name(static_cast<score::SubScore>(i));
    out << ",pdms,epdms";
  }
  out << "\n";
  for (const EvalRow& r : rows) {
    out << csv_field(r.method) << "," << r.scenes << "," << r.frames;
    for (double v : r.l2) out << "," << num(v, 4);
    out << "," << num(r.l2_avg, 4);
    for (double v : r.collision) out << "," << num(v, 4);
    out << "," << num(r.collision_avg, 4) << "," << num(r.replan_ms, 3);
    for (double v : r.collision_moving) out << "," << num(v, 4);
    out << "," << num(r.collision_moving_avg, 4);
    for (double v : r.collision_static) out << "," << num(v, 4);
    out << "," << num(r.collision_static_avg, 4);
    for (int i = 0; scored && i < score::kSubScores + 2; ++i) {
      out << ",";
      if (!r.driving) continue;
      const double v = i < score::kSubScores    ? r.driving->sub[static_cast<std::size_t>(i)]
                       : i == score::kSubScores ? r.driving->pdms
                                                : r.driving->epdms;
      out << num(v, 4);
    }
    out << "\n";
  }
  return out.str();
}

std::string markdown_table(const std::vector<EvalRow>& rows, const std::vector<int>& horizons,
                           bool averages, bool replan_time) {
  std::ostringstream out;
  out << "| method | frames |";
  for (int h : horizons) out << " L2@" << h << "s (m) |";
  if (averages) out << " L2 avg |";
  for (int h : horizons) out << " Col.@" << h << "s (%) |";
  if (averages) out << " Col. avg |";
  if (replan_time) out << " replan (ms) |";
  out << "\n|---|---:|";
  const std::size_t cols = 2 * horizons.size() + (averages ? 2 : 0) + (replan_time ? 1 : 0);
  for (std::size_t i = 0; i < cols; ++i) out << "---:|";
  out << "\n";
  for (const EvalRow& r : rows) {
    out << "| " << r.method << " | " << r.frames << " |";
    for (int h : horizons) out << " " << num(r.l2[static_cast<std::size_t>(h - 1)], 2) << " |";
    if (averages) out << " " << num(r.l2_avg, 2) << " |";
    for (int h : horizons)
      out << " " << num(r.collision[static_cast<std::size_t>(h - 1)], 2) << " |";
    if (averages) out << " " << num(r.collision_avg, 2) << " |";
    if (replan_time) out << " " << (r.replan_ms > 0 ? num(r.replan_ms, 2) : "–") << " |";
    out << "\n";
  }
  return out.str();
}

std::string driving_table(const std::vector<EvalRow>& rows) {
  bool any = false;
  for (const EvalRow& r : rows) any = any || r.driving.has_value();
  if (!any) return "";
  std::ostringstream out;
  out << "| method | frames | PDMS | EPDMS |";
  for (int i = 0; i < score::kSubScores; ++i)
    out << " " << score::column_name(static_cast<score::SubScore>(i)) << " |";
  out << "\n|---|---:|---:|---:|";
  for (int i = 0; i < score::kSubScores; ++i) out << "---:|";
  out << "\n";
  for (const EvalRow& r : rows) {
    if (!r.driving) continue;
    const DrivingMeans& d = *r.driving;
    out << "| " << r.method << " | " << d.frames << " | " << num(d.pdms, 3) << " | "
        << num(d.epdms, 3) << " |";
    for (double v : d.sub) out << " " << num(v, 3) << " |";
    out << "\n";
  }
  return out.str();
}

}  // namespace gw::eval
