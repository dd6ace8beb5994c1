#include "gw/check/check_report.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "gw/input_file.hpp"

namespace gw::check {

namespace {

using Status = CheckOutcome::Status;

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

std::string base64(const std::uint8_t* data, std::size_t n) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v =
        (data[i] << 16) | (i + 1 < n ? data[i + 1] << 8 : 0) | (i + 2 < n ? data[i + 2] : 0);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < n ? k[(v >> 6) & 63] : '=';
    out += i + 2 < n ? k[v & 63] : '=';
  }
  return out;
}

// An <img> of the PNG at `path`, embedded; a note when it cannot be read.
std::string embedded_png(const std::string& path, const std::string& what) {
  if (path.empty()) return "<p class=\"none\">no " + what + "</p>";
  try {
    const auto bytes = FileBytes::read(path, kMaxBinaryFileBytes);
    return "<img alt=\"" + xml_escape(what) + "\" title=\"" + xml_escape(path) +
           "\" src=\"data:image/png;base64," + base64(bytes->data(), bytes->size()) + "\">";
  } catch (const std::exception& e) {
    return "<p class=\"none\">" + xml_escape(e.what()) + "</p>";
  }
}

}  // namespace

std::string xml_escape(const std::string& s) {
  // XML 1.0 allows tab, line feed, carriage return, U+0020 to U+D7FF, U+E000 to U+FFFD and U+10000
  // up; anything else (control characters, U+FFFE, U+FFFF, bytes that are no UTF-8) is not
  // allowed even escaped, so it becomes U+FFFD.
  static const std::string kReplacement = "\xef\xbf\xbd";
  std::string out;
  out.reserve(s.size());
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = byte(i);
    if (c < 0x80) {
      switch (c) {
        case '&':
          out += "&amp;";
          break;
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '"':
          out += "&quot;";
          break;
        case '\'':
          out += "&apos;";
          break;
        default:
          if (c < 0x20 && c != '\n' && c != '\t' && c != '\r') {
            out += kReplacement;
          } else {
            out += static_cast<char>(c);
          }
      }
      ++i;
      continue;
    }
    const std::size_t len = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc0 ? 2 : 0;
    std::uint32_t cp = len == 4 ? c & 0x07u : len == 3 ? c & 0x0fu : c & 0x1fu;
    bool ok = len != 0 && c < 0xf5 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (byte(i + k) & 0xc0) == 0x80;
      cp = (cp << 6) | (byte(i + k) & 0x3fu);
    }
    const std::uint32_t min = len == 4 ? 0x10000 : len == 3 ? 0x800 : 0x80;
    ok = ok && cp >= min && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff);
    if (!ok) {  // no UTF-8: one replacement per byte
      out += kReplacement;
      ++i;
      continue;
    }
    const bool allowed = cp != 0xfffe && cp != 0xffff && !(cp >= 0x80 && cp <= 0x9f);
    if (allowed) {
      out.append(s, i, len);
    } else {
      out += kReplacement;
    }
    i += len;
  }
  return out;
}

std::string junit_xml(const std::string& suite, const std::vector<CheckOutcome>& outcomes) {
  int failures = 0, errors = 0;
  double total = 0;
  for (const CheckOutcome& o : outcomes) {
    failures += o.status == Status::Failed;
    errors += o.status == Status::Error;
    total += o.seconds;
  }
  const std::string counts = " tests=\"" + std::to_string(outcomes.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" time=\"" + seconds(total) + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"" + xml_escape(suite) + "\"" + counts + ">\n";
  x += "  <testsuite name=\"" + xml_escape(suite) + "\"" + counts + " skipped=\"0\">\n";
  for (const CheckOutcome& o : outcomes) {
    x += "    <testcase name=\"" + xml_escape(o.name) + "\" classname=\"" + xml_escape(suite) +
         "\" time=\"" + seconds(o.seconds) + "\"";
    if (o.status == Status::Passed) {
      x += "/>\n";
      continue;
    }
    const char* tag = o.status == Status::Failed ? "failure" : "error";
    x += ">\n      <" + std::string(tag) + " message=\"" + xml_escape(o.message) + "\" type=\"" +
         (o.status == Status::Failed ? "mismatch" : "error") + "\">" + xml_escape(o.message);
    if (!o.difference.empty()) x += "\ndifference image: " + xml_escape(o.difference);
    x += "</" + std::string(tag) + ">\n    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

std::string html_report(const std::string& suite, const std::vector<CheckOutcome>& outcomes) {
  int passed = 0;
  for (const CheckOutcome& o : outcomes) passed += o.status == Status::Passed;
  std::string h =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + xml_escape(suite) +
      "</title>\n<style>body{font-family:sans-serif;background:#1d2024;color:#ddd;margin:2em}"
      "h2.failed{color:#f06}h2.error{color:#fa0}.row{display:flex;gap:1em}"
      ".row figure{margin:0;flex:1}.row img{width:100%;border:1px solid #555}"
      "figcaption{color:#aaa;font-size:90%}.none{color:#888}li{color:#8c8}</style></head>\n"
      "<body>\n<h1>" +
      xml_escape(suite) + "</h1>\n<p class=\"summary\">" + std::to_string(passed) + " of " +
      std::to_string(outcomes.size()) + " checks passed, " +
      std::to_string(outcomes.size() - passed) + " failed</p>\n";
  for (const CheckOutcome& o : outcomes) {
    if (o.status == Status::Passed) continue;
    const bool failed = o.status == Status::Failed;
    h += "<section class=\"case\" id=\"" + xml_escape(o.name) + "\">\n<h2 class=\"" +
         (failed ? "failed" : "error") + "\">" + (failed ? "FAILED: " : "ERROR: ") +
         xml_escape(o.name) + "</h2>\n<p>" + xml_escape(o.message) + "</p>\n";
    if (!o.candidate.empty() || !o.golden.empty()) {
      h += "<div class=\"row\">\n";
      h += "<figure>" + embedded_png(o.golden, "golden") + "<figcaption>golden " +
           xml_escape(o.golden) + "</figcaption></figure>\n";
      h += "<figure>" + embedded_png(o.candidate, "candidate") + "<figcaption>candidate " +
           xml_escape(o.candidate) + "</figcaption></figure>\n";
      h += "<figure class=\"difference\">" + embedded_png(o.difference, "difference") +
           "<figcaption>difference (differing pixels in red)</figcaption></figure>\n";
      h += "</div>\n";
    }
    h += "</section>\n";
  }
  h += "<h2>Passed</h2>\n<ul>\n";
  for (const CheckOutcome& o : outcomes) {
    if (o.status == Status::Passed)
      h += "<li>" + xml_escape(o.name) + ": " + xml_escape(o.message) + "</li>\n";
  }
  h += "</ul>\n</body></html>\n";
  return h;
}

}  // namespace gw::check
