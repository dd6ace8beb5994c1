#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gw/check/check_report.hpp"
#include "gw/check/snapshot_suite.hpp"
#include "gw/image/image_compare.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"
#include "headless_context.hpp"
#include "snapshot.hpp"
#include "usage_error.hpp"
#include "view_options.hpp"

namespace gw::app {

namespace {

namespace fs = std::filesystem;
using check::CheckOutcome;
using Status = CheckOutcome::Status;

struct CheckOptions {
  std::string suite, junit, html, out = "gwdebug-check";
  std::vector<std::string> vars, cases, tags;
  bool update = false;
};

// A case's scene and options read as gwdebug's own command line reads them.
ViewOptions case_view(const check::SnapshotCase& c) {
  CLI::App parser("case");
  ViewOptions view;
  parser.add_option("scene", view.scene)->required();
  view.add_to(parser);
  std::vector<std::string> args{c.scene};
  args.insert(args.end(), c.options.begin(), c.options.end());
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector last argument first
  try {
    parser.parse(args);
  } catch (const CLI::ParseError& e) {
    throw UsageError("options", e.what());
  }
  return view;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The picture against its golden (or, with --update, into it).
CheckOutcome compare_case(const check::SnapshotCase& c, const image::RgbaImage& img,
                          const std::string& candidate, bool update) {
  CheckOutcome o;
  o.name = c.name;
  o.candidate = candidate;
  const image::CompareTolerance tol{c.channel_tolerance, c.threshold};
  // In a folder of their own: case names hold no slash, so no case's candidate is another's
  // difference image.
  const fs::path candidate_path(candidate);
  const std::string difference =
      (candidate_path.parent_path() / "differences" / candidate_path.filename()).string();
  std::error_code ec;
  fs::remove(difference, ec);  // one of an earlier run would be taken for this run's
  if (!fs::exists(c.golden)) {
    if (update) {
      fs::create_directories(fs::path(c.golden).parent_path().empty()
                                 ? fs::path(".")
                                 : fs::path(c.golden).parent_path());
      image::write_png(c.golden, img);
      o.message = "new golden " + c.golden;
      return o;
    }
    o.status = Status::Failed;
    o.message = "no golden " + c.golden + ": the candidate is " + candidate +
                " (copy it there to accept it, or run with --update)";
    return o;
  }
  const image::RgbaImage golden = image::read_png(c.golden);
  const image::CompareResult r = image::compare_images(img, golden, tol);
  if (update) {
    if (r.matches) {
      o.message = "unchanged (" + r.describe() + ")";
    } else {
      image::write_png(c.golden, img);
      o.message = "updated " + c.golden + " (" + r.describe() + ")";
    }
    return o;
  }
  o.golden = c.golden;
  if (r.matches) {
    o.message = "matches " + c.golden + ": " + r.describe();
    return o;
  }
  o.status = Status::Failed;
  o.difference = difference;
  fs::create_directories(fs::path(difference).parent_path());
  image::write_png(o.difference, image::difference_image(img, golden, tol));
  o.message = "does not match " + c.golden + ": " + r.describe();
  return o;
}

// The proof that the case's options matter: its picture is not the other case's golden.
CheckOutcome differs_case(const check::SnapshotCase& c, const check::SnapshotCase& other,
                          const image::RgbaImage& img) {
  CheckOutcome o;
  o.name = c.name + " differs from " + other.name;
  if (!fs::exists(other.golden)) {
    o.status = Status::Error;
    o.message = "no golden " + other.golden + " to differ from";
    return o;
  }
  const image::CompareTolerance tol{other.channel_tolerance, 0.001};
  const image::CompareResult r = image::compare_images(img, image::read_png(other.golden), tol);
  if (r.matches) {
    o.status = Status::Failed;
    o.message = "the picture matches " + other.golden + " (" + r.describe() +
                "): its options changed nothing visible";
  } else {
    o.message = "differs from " + other.golden + ": " + r.describe();
  }
  return o;
}

// Candidates written into the folder of a golden would overwrite it (a failed check would then
// pass the next run): --out may hold none of the suite's goldens, at any depth.
void refuse_out_holding_goldens(const check::SnapshotSuite& suite, const std::string& out) {
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(fs::absolute(out), ec);
  if (ec) return;
  if (dir.filename().empty()) dir = dir.parent_path();  // "DIR/"
  for (const check::SnapshotCase& c : suite.cases) {
    const fs::path golden = fs::weakly_canonical(fs::absolute(c.golden), ec);
    if (ec) continue;
    const auto [d, g] = std::mismatch(dir.begin(), dir.end(), golden.begin(), golden.end());
    if (d == dir.end() && g != golden.end()) {
      throw UsageError("--out", out + " holds the golden " + c.golden + " of case '" + c.name +
                                    "': the candidates would overwrite it (give another folder)");
    }
  }
}

std::vector<const check::SnapshotCase*> chosen_cases(const check::SnapshotSuite& suite,
                                                     const CheckOptions& o) {
  for (const std::string& name : o.cases) {
    if (!suite.find(name)) throw UsageError("--case", "no case '" + name + "' in " + o.suite);
  }
  std::vector<const check::SnapshotCase*> chosen;
  for (const check::SnapshotCase& c : suite.cases) {
    const bool named = o.cases.empty() || std::count(o.cases.begin(), o.cases.end(), c.name);
    const bool tagged =
        o.tags.empty() || std::any_of(o.tags.begin(), o.tags.end(), [&](const std::string& t) {
          return std::count(c.tags.begin(), c.tags.end(), t) > 0;
        });
    if (named && tagged) chosen.push_back(&c);
  }
  if (chosen.empty()) throw UsageError("--tag", "no case of " + o.suite + " has these tags");
  return chosen;
}

int run_check(const CheckOptions& o) {
  std::map<std::string, std::string> vars;
  for (const std::string& v : o.vars) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--var", "expected NAME=VALUE, found '" + v + "'");
    vars[v.substr(0, eq)] = v.substr(eq + 1);
  }
  const check::SnapshotSuite suite = check::load_snapshot_suite(o.suite, vars);
  const auto chosen = chosen_cases(suite, o);
  refuse_out_holding_goldens(suite, o.out);
  fs::create_directories(o.out);
  const auto context = HeadlessContext::create();
  std::vector<CheckOutcome> outcomes;
  for (const check::SnapshotCase* c : chosen) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string candidate = (fs::path(o.out) / (c->name + ".png")).string();
    std::vector<CheckOutcome> mine;
    try {
      const image::RgbaImage img = render_view(case_view(*c));
      image::write_png(candidate, img);
      mine.push_back(compare_case(*c, img, candidate, o.update));
      if (!o.update && !c->differs_from.empty())
        mine.push_back(differs_case(*c, *suite.find(c->differs_from), img));
    } catch (const std::exception& e) {
      CheckOutcome error;
      error.name = c->name;
      error.status = Status::Error;
      error.message = e.what();
      mine.push_back(error);
    }
    const double s = seconds_since(t0);
    for (CheckOutcome& m : mine) {
      m.seconds = s / static_cast<double>(mine.size());
      const char* word = m.status == Status::Passed   ? "ok"
                         : m.status == Status::Failed ? "FAILED"
                                                      : "ERROR";
      (m.status == Status::Passed ? std::cout : std::cerr)
          << word << " " << m.name << ": " << printable(m.message, 1600) << "\n";
      outcomes.push_back(std::move(m));
    }
  }
  const auto count = [&](Status st) {
    return std::count_if(outcomes.begin(), outcomes.end(),
                         [&](const CheckOutcome& m) { return m.status == st; });
  };
  if (!o.junit.empty()) write_file_atomically(o.junit, check::junit_xml(suite.name, outcomes));
  if (!o.html.empty()) write_file_atomically(o.html, check::html_report(suite.name, outcomes));
  std::cout << suite.name << ": " << count(Status::Passed) << " of " << outcomes.size()
            << " checks passed, " << count(Status::Failed) << " failed, " << count(Status::Error)
            << " could not run (" << context->description() << ")\n";
  if (count(Status::Error) > 0) return 1;
  return count(Status::Failed) > 0 ? 3 : 0;
}

}  // namespace

Action add_check_command(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Run a screenshot suite (SUITE.json): render each case headless, compare it with "
      "its golden; exit 3 on a mismatch, 1 when a case cannot run");
  cmd->add_option("suite", o->suite, "The suite file (docs/cli.md: gwdebug check)")->required();
  cmd->add_option("--junit", o->junit, "Write a JUnit XML report (Jenkins, GitLab, GitHub)");
  cmd->add_option("--html", o->html,
                  "Write an HTML report: golden, candidate and difference of each failed case");
  cmd->add_flag("--update", o->update,
                "Write each candidate over its golden where they differ (and the missing ones); "
                "lists what changed");
  cmd->add_option("--out", o->out, "Folder of the candidates and difference images")
      ->capture_default_str();
  cmd->add_option("--var", o->vars, "NAME=VALUE for ${NAME} in the suite (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--case", o->cases, "Run only this case (repeatable)")->allow_extra_args(false);
  cmd->add_option("--tag", o->tags, "Run only the cases with this tag (repeatable)")
      ->allow_extra_args(false);
  return [o]() { return run_check(*o); };
}

}  // namespace gw::app
