#include "gw/check/snapshot_suite.hpp"

#include <cstdint>
#include <filesystem>
#include <set>

#include "gw/input_file.hpp"
#include "gw/json_input.hpp"
#include "gw/load_error.hpp"

namespace gw::check {

namespace fs = std::filesystem;

namespace {

using Json = nlohmann::json;

class SuiteReader {
 public:
  SuiteReader(const std::string& path, std::map<std::string, std::string> vars)
      : path_(path), vars_(std::move(vars)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw LoadError(path_, field, message);
  }

  void only_keys(const Json& o, const std::string& at, const std::set<std::string>& known) const {
    if (!o.is_object()) fail(at.empty() ? "(top level)" : at, "expected an object");
    for (const auto& [key, value] : o.items()) {
      if (!known.count(key)) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(join(at, key), "unknown key (expected one of " + list + ")");
      }
    }
  }

  static std::string join(const std::string& at, const std::string& key) {
    return at.empty() ? key : at + "." + key;
  }

  // "${VAR}" replaced; an unknown or unclosed one is an error naming the field.
  std::string expand(const std::string& text, const std::string& field) const {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
      if (text.compare(i, 2, "${") != 0) {
        out += text[i++];
        continue;
      }
      const std::size_t end = text.find('}', i);
      if (end == std::string::npos) fail(field, "'${' without its '}' in '" + text + "'");
      const std::string name = text.substr(i + 2, end - i - 2);
      const auto it = vars_.find(name);
      if (it == vars_.end())
        fail(field, "unknown variable ${" + name + "} (give it with --var " + name + "=VALUE)");
      out += it->second;
      i = end + 1;
    }
    return out;
  }

  std::string string(const Json& o, const std::string& at, const char* key, bool required) const {
    if (!o.contains(key)) {
      if (required) fail(join(at, key), "missing");
      return "";
    }
    if (!o[key].is_string()) fail(join(at, key), "expected a string");
    return o[key].get<std::string>();
  }

  std::vector<std::string> strings(const Json& o, const std::string& at, const char* key) const {
    std::vector<std::string> out;
    if (!o.contains(key)) return out;
    const Json& a = o[key];
    if (!a.is_array()) fail(join(at, key), "expected an array of strings");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string f = join(at, key) + "[" + std::to_string(i) + "]";
      if (!a[i].is_string()) fail(f, "expected a string");
      out.push_back(a[i].get<std::string>());
    }
    return out;
  }

  void tolerances(const Json& o, const std::string& at, SnapshotCase& c) const {
    if (o.contains("threshold")) {
      const Json& t = o["threshold"];
      if (!t.is_number() || t.get<double>() < 0 || t.get<double>() > 1)
        fail(join(at, "threshold"), "expected a fraction of pixels in [0, 1]");
      c.threshold = t.get<double>();
    }
    if (o.contains("channel_tolerance")) {
      const Json& t = o["channel_tolerance"];
      if (!t.is_number_integer() || t.get<std::int64_t>() < 0 || t.get<std::int64_t>() > 255)
        fail(join(at, "channel_tolerance"), "expected a whole number in 0..255");
      c.channel_tolerance = t.get<int>();
    }
  }

  std::string resolve(const std::string& p) const {
    if (p.empty() || fs::path(p).is_absolute()) return p;
    return (fs::path(path_).parent_path() / p).lexically_normal().string();
  }

 private:
  std::string path_;
  std::map<std::string, std::string> vars_;
};

}  // namespace

const SnapshotCase* SnapshotSuite::find(const std::string& name) const {
  for (const SnapshotCase& c : cases) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

SnapshotSuite load_snapshot_suite(const std::string& path,
                                  const std::map<std::string, std::string>& vars) {
  const auto bytes = FileBytes::read(path, kMaxJsonFileBytes);
  return parse_snapshot_suite(bytes->text(), path, vars);
}

SnapshotSuite parse_snapshot_suite(std::string_view text, const std::string& path,
                                   const std::map<std::string, std::string>& vars) {
  const Json j = parse_json_input(text, path);
  std::map<std::string, std::string> all = vars;
  const std::string dir = fs::path(path).parent_path().string();
  all.emplace("SUITE_DIR", dir.empty() ? "." : dir);
  const SuiteReader in(path, all);
  in.only_keys(j, "", {"suite", "defaults", "cases"});
  SnapshotSuite suite;
  suite.path = path;
  suite.name = in.string(j, "", "suite", false);
  if (suite.name.empty()) suite.name = fs::path(path).stem().string();

  SnapshotCase defaults;
  if (j.contains("defaults")) {
    in.only_keys(j["defaults"], "defaults", {"options", "threshold", "channel_tolerance"});
    defaults.options = in.strings(j["defaults"], "defaults", "options");
    for (std::size_t i = 0; i < defaults.options.size(); ++i)
      defaults.options[i] =
          in.expand(defaults.options[i], "defaults.options[" + std::to_string(i) + "]");
    in.tolerances(j["defaults"], "defaults", defaults);
  }
  if (!j.contains("cases") || !j["cases"].is_array() || j["cases"].empty())
    in.fail("cases", "expected a non-empty array of cases");
  const Json& cases = j["cases"];
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string at = "cases[" + std::to_string(i) + "]";
    in.only_keys(cases[i], at,
                 {"name", "about", "scene", "options", "golden", "threshold", "channel_tolerance",
                  "differs_from", "tags"});
    SnapshotCase c = defaults;
    c.name = in.string(cases[i], at, "name", true);
    if (c.name.empty() || c.name.find_first_of("/\\ ") != std::string::npos)
      in.fail(at + ".name", "expected a name without spaces or slashes, found '" + c.name + "'");
    if (suite.find(c.name)) in.fail(at + ".name", "'" + c.name + "' names two cases");
    c.about = in.string(cases[i], at, "about", false);
    c.scene = in.resolve(in.expand(in.string(cases[i], at, "scene", true), at + ".scene"));
    const std::vector<std::string> options = in.strings(cases[i], at, "options");
    for (std::size_t k = 0; k < options.size(); ++k)
      c.options.push_back(in.expand(options[k], at + ".options[" + std::to_string(k) + "]"));
    std::string golden = in.string(cases[i], at, "golden", false);
    if (golden.empty()) golden = c.name + ".png";
    c.golden = in.resolve(in.expand(golden, at + ".golden"));
    in.tolerances(cases[i], at, c);
    c.differs_from = in.string(cases[i], at, "differs_from", false);
    c.tags = in.strings(cases[i], at, "tags");
    suite.cases.push_back(std::move(c));
  }
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const SnapshotCase& c = suite.cases[i];
    if (!c.differs_from.empty() && (c.differs_from == c.name || !suite.find(c.differs_from)))
      in.fail("cases[" + std::to_string(i) + "].differs_from",
              "'" + c.differs_from + "' is no other case of this suite");
  }
  return suite;
}

}  // namespace gw::check
