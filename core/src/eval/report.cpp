#include "gw/eval/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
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

std::string with_interval(double v, const Interval& i, int decimals) {
  if (std::isnan(v) || !i.defined()) return num(v, decimals);
  return num(v, decimals) + " [" + num(i.lo, decimals) + ", " + num(i.hi, decimals) + "]";
}

std::string signed_num(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  return (v >= 0 ? "+" : "") + num(v, decimals);
}

// The columns a Markdown table shows, in its order.
std::vector<int> shown_columns(const std::vector<int>& horizons, bool averages) {
  std::vector<int> c;
  for (int h : horizons) c.push_back(h - 1);
  if (averages) c.push_back(kL2Avg);
  for (int h : horizons) c.push_back(kCollisionFirst + h - 1);
  if (averages) c.push_back(kCollisionAvg);
  return c;
}

std::string column_heading(int c) {
  if (c < 6) return "L2@" + std::to_string(c + 1) + "s (m)";
  if (c == kL2Avg) return "L2 avg";
  if (c < kCollisionAvg) return "Col.@" + std::to_string(c - kCollisionFirst + 1) + "s (%)";
  if (c == kCollisionAvg) return "Col. avg";
  return c == kPdms ? "PDMS" : "EPDMS";
}

}  // namespace

TableStatistics table_statistics(const std::vector<EvalRow>& rows,
                                 const std::vector<FrameResult>& frames, const Bootstrap& b,
                                 std::size_t base) {
  TableStatistics t;
  t.bootstrap = b;
  t.base = base;
  std::vector<std::vector<FrameResult>> of_row(rows.size());
  std::set<std::string> scenes;
  for (const FrameResult& f : frames) {
    scenes.insert(f.scene);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].method == f.method) {
        of_row[i].push_back(f);
        break;
      }
    }
  }
  t.scenes = static_cast<int>(scenes.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    RowStatistics r;
    r.interval = mean_intervals(of_row[i], b);
    if (i != base && base < rows.size()) r.paired = paired_difference(of_row[i], of_row[base], b);
    t.rows.push_back(std::move(r));
  }
  return t;
}

std::string csv_field(const std::string& raw) {
  // Names come from files and planners: no terminal escapes or line breaks reach the CSV.
  const std::string s = printable(raw, raw.size() + 1);
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_table(const std::vector<EvalRow>& rows, const TableStatistics* stats) {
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
  if (stats) {
    for (int c = 0; c < kMeanColumns; ++c)
      out << "," << mean_column_name(c) << "_lo," << mean_column_name(c) << "_hi";
    for (int c = 0; c < kMeanColumns; ++c) {
      const std::string n = "d_" + mean_column_name(c);
      out << "," << n << "," << n << "_lo," << n << "_hi";
    }
  }
  out << "\n";
  for (std::size_t row = 0; row < rows.size(); ++row) {
    const EvalRow& r = rows[row];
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
    if (stats && row < stats->rows.size()) {
      const RowStatistics& st = stats->rows[row];
      const auto bound = [](double v) { return std::isfinite(v) ? num(v, 4) : std::string(); };
      for (const Interval& i : st.interval) out << "," << bound(i.lo) << "," << bound(i.hi);
      for (int c = 0; c < kMeanColumns; ++c) {
        if (!st.paired) {
          out << ",,,";
          continue;
        }
        const auto k = static_cast<std::size_t>(c);
        out << "," << bound(st.paired->difference[k]) << "," << bound(st.paired->interval[k].lo)
            << "," << bound(st.paired->interval[k].hi);
      }
    }
    out << "\n";
  }
  return out.str();
}

std::string markdown_table(const std::vector<EvalRow>& rows, const std::vector<int>& horizons,
                           bool averages, bool replan_time, const TableStatistics* stats) {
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
  for (std::size_t row = 0; row < rows.size(); ++row) {
    const EvalRow& r = rows[row];
    const auto cell = [&](double v, int column) {
      if (!stats || row >= stats->rows.size()) return num(v, 2);
      return with_interval(v, stats->rows[row].interval[static_cast<std::size_t>(column)], 2);
    };
    out << "| " << r.method << " | " << r.frames << " |";
    for (int h : horizons) out << " " << cell(r.l2[static_cast<std::size_t>(h - 1)], h - 1) << " |";
    if (averages) out << " " << cell(r.l2_avg, kL2Avg) << " |";
    for (int h : horizons)
      out << " " << cell(r.collision[static_cast<std::size_t>(h - 1)], kCollisionFirst + h - 1)
          << " |";
    if (averages) out << " " << cell(r.collision_avg, kCollisionAvg) << " |";
    if (replan_time) out << " " << (r.replan_ms > 0 ? num(r.replan_ms, 2) : "–") << " |";
    out << "\n";
  }
  return out.str();
}

std::string paired_table(const std::vector<EvalRow>& rows, const TableStatistics& stats,
                         const std::vector<int>& horizons, bool averages) {
  if (rows.size() < 2 || stats.base >= rows.size()) return "";
  std::vector<int> columns = shown_columns(horizons, averages);
  const bool scored =
      std::any_of(rows.begin(), rows.end(), [](const EvalRow& r) { return r.driving; });
  if (scored) columns.insert(columns.end(), {kPdms, kEpdms});
  std::ostringstream out;
  char level[16];
  std::snprintf(level, sizeof level, "%g", 100 * stats.bootstrap.level);
  out << "Paired differences from " << rows[stats.base].method << " (this row minus it, on the "
      << "frames both scored; " << level << " % intervals from " << stats.bootstrap.resamples
      << " bootstrap resamples of the scenes, fixed seed; * : the interval excludes zero, "
      << "else not distinguishable on these scenes):\n\n| method | frames | scenes |";
  for (int c : columns) out << " Δ " << column_heading(c) << " |";
  out << "\n|---|---:|---:|";
  for (std::size_t i = 0; i < columns.size(); ++i) out << "---:|";
  out << "\n";
  for (std::size_t row = 0; row < rows.size(); ++row) {
    if (row == stats.base || row >= stats.rows.size() || !stats.rows[row].paired) continue;
    const PairedDifference& d = *stats.rows[row].paired;
    out << "| " << rows[row].method << " | " << d.frames << " | " << d.scenes << " |";
    for (int c : columns) {
      const auto k = static_cast<std::size_t>(c);
      const int decimals = c >= kPdms ? 3 : 2;
      out << " " << signed_num(d.difference[k], decimals);
      if (d.interval[k].defined()) {
        out << " [" << signed_num(d.interval[k].lo, decimals) << ", "
            << signed_num(d.interval[k].hi, decimals) << "]"
            << (d.interval[k].excludes_zero() ? " *" : "");
      }
      out << " |";
    }
    out << "\n";
  }
  return out.str();
}

std::string driving_table(const std::vector<EvalRow>& rows, const TableStatistics* stats) {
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
  for (std::size_t row = 0; row < rows.size(); ++row) {
    const EvalRow& r = rows[row];
    if (!r.driving) continue;
    const DrivingMeans& d = *r.driving;
    const auto cell = [&](double v, int column) {
      if (!stats || row >= stats->rows.size()) return num(v, 3);
      return with_interval(v, stats->rows[row].interval[static_cast<std::size_t>(column)], 3);
    };
    out << "| " << r.method << " | " << d.frames << " | " << cell(d.pdms, kPdms) << " | "
        << cell(d.epdms, kEpdms) << " |";
    for (double v : d.sub) out << " " << num(v, 3) << " |";
    out << "\n";
  }
  return out.str();
}

}  // namespace gw::eval
