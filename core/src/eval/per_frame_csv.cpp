#include "gw/eval/per_frame_csv.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

#include "gw/eval/report.hpp"
#include "gw/eval/run_store.hpp"
#include "gw/input_file.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_validation.hpp"

namespace gw::eval {

namespace {

// Exact: the shortest text that reads back to the same double.
std::string exact(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return {buf, end};
}

std::string fixed(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

std::vector<std::string> per_frame_columns() {
  std::vector<std::string> c{"scene", "frame", "timestamp", "method", "settings"};
  for (const char* m : {"l2_", "col_"}) {
    for (int h = 1; h <= 6; ++h) c.push_back(m + std::to_string(h) + "s");
  }
  for (const char* m :
       {"partner_id", "partner_class", "partner_step", "chosen_mode", "confidence", "replan_ms"})
    c.emplace_back(m);
  for (const char* m : {"col_moving_", "col_static_"}) {
    for (int h = 1; h <= 6; ++h) c.push_back(m + std::to_string(h) + "s");
  }
  c.emplace_back("partner_role");
  for (int i = 0; i < score::kSubScores; ++i)
    c.emplace_back(score::column_name(static_cast<score::SubScore>(i)));
  for (const char* m : {"pdms", "epdms", "ep_v1", "ttc_v1", "score_filtered", "score_reason"})
    c.emplace_back(m);
  return c;
}

namespace {

// Files written before the partner_role column read as before, without it, and those before the
// driving score without its columns.
constexpr std::size_t kColumnsWithoutRole = 35;
constexpr std::size_t kColumnsWithoutScore = 36;

constexpr std::pair<debug::AgentFrameRole, std::string_view> kRoleTokens[] = {
    {debug::AgentFrameRole::Neighbour, "neighbour"},
    {debug::AgentFrameRole::Trimmed, "trimmed"},
    {debug::AgentFrameRole::OutsideTau, "outside_tau"},
    {debug::AgentFrameRole::Excluded, "excluded"},
    {debug::AgentFrameRole::NotNeighbour, "not_neighbour"},
    {debug::AgentFrameRole::Absent, "entered_later"}};

std::string_view role_token(const std::optional<debug::AgentFrameRole>& r) {
  for (const auto& [role, token] : kRoleTokens) {
    if (r == role) return token;
  }
  return "";
}

// The fields of one CSV line (RFC 4180 quoting); false when a quote is left open.
bool split_line(std::string_view line, std::vector<std::string>& fields) {
  fields.assign(1, "");
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        fields.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return !quoted;
}

// What a per-frame file may hold: every plan and log stays within the scene's coordinate bound,
// a plan has at most 64 modes (the protocol's bound) and a replan takes less than a day.
constexpr double kMaxL2Metres = 4 * kMaxSceneCoordinate;
constexpr long long kMaxPlanSteps = 100000;
constexpr long long kMaxPlanModes = 64;
constexpr double kMaxReplanMs = 86400e3;

class LineReader {
 public:
  LineReader(const std::string& source, std::size_t line, const std::vector<std::string>& names,
             const std::vector<std::string>& fields)
      : source_(source), line_(line), names_(names), fields_(fields) {}

  const std::string& text(std::size_t c) const { return fields_[c]; }
  std::size_t columns() const { return fields_.size(); }

  // NaN for an empty field.
  double number(std::size_t c) const {
    const std::string& f = fields_[c];
    if (f.empty()) return std::nan("");
    double v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v))
      fail(c, "expected a number, found '" + quoted(c) + "'");
    return v;
  }

  // NaN for an empty field; else a number in [lowest, highest].
  double bounded(std::size_t c, double lowest, double highest) const {
    const double v = number(c);
    if (!std::isnan(v) && !(v >= lowest && v <= highest)) {
      char range[64];
      std::snprintf(range, sizeof range, "[%g, %g]", lowest, highest);
      fail(c, std::string("expected a number in ") + range + ", found '" + quoted(c) + "'");
    }
    return v;
  }

  // `absent` for an empty field; else a whole number in [lowest, highest].
  long long integer(std::size_t c, long long absent, long long lowest,
                    long long highest = INT_MAX) const {
    const std::string& f = fields_[c];
    if (f.empty()) return absent;
    long long v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size() || v < lowest || v > highest)
      fail(c, "expected a whole number in [" + std::to_string(lowest) + ", " +
                  std::to_string(highest) + "], found '" + quoted(c) + "'");
    return v;
  }

  // The field as a message quotes it: control characters escaped, at most 40 characters.
  std::string quoted(std::size_t c) const { return printable(fields_[c], 40); }

  [[noreturn]] void fail(std::size_t c, const std::string& message) const {
    throw LoadError(source_, "line " + std::to_string(line_) + ": " + names_[c], message);
  }

 private:
  const std::string& source_;
  std::size_t line_;
  const std::vector<std::string>& names_;
  const std::vector<std::string>& fields_;
};

// A score in [0, 1] or nothing.
std::optional<double> unit_score(const LineReader& in, std::size_t c) {
  const double v = in.number(c);
  if (std::isnan(v)) return std::nullopt;
  if (v < 0 || v > 1) in.fail(c, "a score in [0, 1], found '" + in.quoted(c) + "'");
  return v;
}

// The driving-score columns from `first` on; nothing when they are all empty.
std::optional<DrivingScores> parse_driving(const LineReader& in, std::size_t first) {
  bool any = false;
  for (std::size_t c = first; c < in.columns(); ++c) any = any || !in.text(c).empty();
  if (!any) return std::nullopt;
  DrivingScores d;
  std::size_t c = first;
  for (auto& v : d.sub) v = unit_score(in, c++);
  d.pdms = unit_score(in, c++);
  d.epdms = unit_score(in, c++);
  d.ep_v1 = unit_score(in, c++);
  d.ttc_v1 = unit_score(in, c++);
  d.filtered = in.text(c++);
  d.reason = in.text(c++);
  return d;
}

FrameResult parse_result(const LineReader& in) {
  FrameResult r;
  r.scene = in.text(0);
  if (r.scene.empty()) in.fail(0, "empty");
  r.frame = static_cast<std::size_t>(in.integer(1, -1, 0, kMaxRunSceneFrames - 1));
  if (in.text(1).empty()) in.fail(1, "empty");
  r.timestamp = in.bounded(2, -kMaxSceneTimestamp, kMaxSceneTimestamp);
  r.method = in.text(3);
  if (r.method.empty()) in.fail(3, "empty");
  r.settings = in.text(4);
  HorizonScores s;
  bool any = false;
  for (std::size_t h = 0; h < 6; ++h) {
    s.l2[h] = in.bounded(5 + h, 0, kMaxL2Metres);
    s.collision[h] = in.number(11 + h);
    if (std::isfinite(s.l2[h]) != std::isfinite(s.collision[h]))
      in.fail(5 + h, "an L2 without its collision (or the other way round)");
    if (std::isfinite(s.collision[h]) && (s.collision[h] < 0 || s.collision[h] > 1))
      in.fail(11 + h, "a fraction of steps in [0, 1], found '" + in.quoted(11 + h) + "'");
    any = any || std::isfinite(s.l2[h]);
    for (std::size_t c : {23 + h, 29 + h}) {
      double& v = c < 29 ? s.collision_moving[h] : s.collision_static[h];
      v = in.number(c);
      if (std::isfinite(v) != std::isfinite(s.l2[h]))
        in.fail(c, "a collision share without its L2 (or the other way round)");
      if (std::isfinite(v) && (v < 0 || v > 1))
        in.fail(c, "a fraction of steps in [0, 1], found '" + in.quoted(c) + "'");
    }
  }
  if (any) r.scores = s;
  r.partner_id = in.integer(17, -1, 0);
  if (!in.text(18).empty()) {
    const auto c = parse_agent_class(in.text(18));
    if (!c) in.fail(18, "not an agent class: '" + in.quoted(18) + "'");
    r.partner_class = *c;
  }
  r.partner_step = static_cast<int>(in.integer(19, -1, 0, kMaxPlanSteps));
  r.chosen_mode = static_cast<int>(in.integer(20, -1, 0, kMaxPlanModes - 1));
  r.confidence = in.bounded(21, 0, 1);
  r.replan_ms = in.bounded(22, 0, kMaxReplanMs);
  if (in.columns() > kColumnsWithoutRole && !in.text(kColumnsWithoutRole).empty()) {
    const std::string& t = in.text(kColumnsWithoutRole);
    bool known = false;
    for (const auto& [role, token] : kRoleTokens) {
      if (t == token) {
        r.partner_role = role;
        known = true;
      }
    }
    if (!known) {
      in.fail(kColumnsWithoutRole,
              "expected neighbour, trimmed, outside_tau, excluded, not_neighbour or entered_later, "
              "found '" +
                  in.quoted(kColumnsWithoutRole) + "'");
    }
    if (r.partner_id < 0) in.fail(kColumnsWithoutRole, "a partner role without a partner_id");
  }
  if (in.columns() > kColumnsWithoutScore) r.driving = parse_driving(in, kColumnsWithoutScore);
  return r;
}

}  // namespace

std::string per_frame_csv(const std::vector<FrameResult>& rows) {
  // Runs without --score navsim write the columns of before, which every older reader reads.
  const bool scored =
      std::any_of(rows.begin(), rows.end(), [](const FrameResult& r) { return r.driving; });
  std::vector<std::string> columns = per_frame_columns();
  if (!scored) columns.resize(kColumnsWithoutScore);
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ",") + c;
  out += "\n";
  for (const FrameResult& r : rows) {
    out += csv_field(r.scene) + "," + std::to_string(r.frame) + "," + fixed(r.timestamp, "%.3f") +
           "," + csv_field(r.method) + "," + csv_field(r.settings);
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t h = 0; h < 6; ++h) {
        out += ",";
        if (r.scores) out += exact(pass == 0 ? r.scores->l2[h] : r.scores->collision[h]);
      }
    }
    const bool partner = r.partner_id >= 0;
    out += "," + (partner ? std::to_string(r.partner_id) : std::string()) + "," +
           (partner ? std::string(to_string(r.partner_class)) : std::string()) + "," +
           (r.partner_step >= 0 ? std::to_string(r.partner_step) : std::string()) + "," +
           (r.chosen_mode >= 0 ? std::to_string(r.chosen_mode) : std::string()) + "," +
           exact(r.confidence) + "," + fixed(r.replan_ms, "%.3f");
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t h = 0; h < 6; ++h) {
        out += ",";
        if (r.scores)
          out += exact(pass == 0 ? r.scores->collision_moving[h] : r.scores->collision_static[h]);
      }
    }
    out += ",";
    out += role_token(r.partner_role);
    const auto score_field = [&](const std::optional<double>& v) {
      out += ",";
      if (v) out += exact(*v);
    };
    if (r.driving) {
      for (const auto& v : r.driving->sub) score_field(v);
      for (const auto& v : {r.driving->pdms, r.driving->epdms, r.driving->ep_v1, r.driving->ttc_v1})
        score_field(v);
      out += "," + csv_field(r.driving->filtered) + "," + csv_field(r.driving->reason);
    } else if (scored) {
      out += std::string(score::kSubScores + 6, ',');
    }
    out += "\n";
  }
  return out;
}

std::vector<FrameResult> read_per_frame_csv(const std::string& text, const std::string& source) {
  std::vector<std::string> names = per_frame_columns();
  std::vector<FrameResult> rows;
  std::vector<std::string> fields;
  std::size_t line_no = 0, begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    begin = end + 1;
    ++line_no;
    if (!split_line(line, fields))
      throw LoadError(source, "line " + std::to_string(line_no), "a quoted field is not closed");
    if (line_no == 1) {
      for (const std::size_t older : {kColumnsWithoutRole, kColumnsWithoutScore}) {
        if (fields.size() == older && std::equal(fields.begin(), fields.end(), names.begin()))
          names.resize(older);
      }
      if (fields != names) {
        throw LoadError(source, "line 1",
                        "not a per-frame file of gwdebug eval --per-frame (expected the columns "
                        "scene,frame,timestamp,method,settings,l2_1s,...)");
      }
      continue;
    }
    if (line.empty()) continue;
    if (fields.size() != names.size()) {
      throw LoadError(source, "line " + std::to_string(line_no),
                      "expected " + std::to_string(names.size()) + " fields, found " +
                          std::to_string(fields.size()));
    }
    rows.push_back(parse_result(LineReader(source, line_no, names, fields)));
  }
  if (line_no == 0) throw LoadError(source, "line 1", "empty file, expected the column names");
  return rows;
}

std::vector<FrameResult> load_per_frame_csv(const std::string& path) {
  const auto bytes = FileBytes::read(path, kMaxJsonFileBytes);
  return read_per_frame_csv(std::string(bytes->text()), path);
}

}  // namespace gw::eval
