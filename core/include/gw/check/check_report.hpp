#pragma once

#include <string>
#include <vector>

namespace gw::check {

// What became of one check of a suite: a case against its golden, or its differs_from proof.
struct CheckOutcome {
  enum class Status { Passed, Failed, Error };
  std::string name;  // the case; "NAME differs from OTHER" for a differs_from proof
  Status status = Status::Passed;
  std::string message;  // one line: the comparison, or why it failed or could not run
  double seconds = 0;
  // The pictures of a failed comparison (empty when there are none): shown in the HTML report.
  std::string golden, candidate, difference;
};

// JUnit XML as Jenkins, GitLab and GitHub Actions read it: <testsuites> with one <testsuite>
// (tests, failures, errors, time) and a <testcase> per outcome, with <failure> or <error>.
std::string junit_xml(const std::string& suite, const std::vector<CheckOutcome>& outcomes);

// One self-contained HTML page: a summary line, then per failed check its name, message and the
// golden, the candidate and the difference side by side (PNGs embedded as data URIs), then the
// passed checks as a list.
std::string html_report(const std::string& suite, const std::vector<CheckOutcome>& outcomes);

// Characters escaped for XML and HTML text and attributes.
std::string xml_escape(const std::string& s);

}  // namespace gw::check
