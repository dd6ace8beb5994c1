#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "gw/check/check_report.hpp"

namespace gw::check {

namespace {

bool well_formed(const std::string& xml) {
  tinyxml2::XMLDocument doc;
  return doc.Parse(xml.c_str(), xml.size()) == tinyxml2::XML_SUCCESS;
}

}  // namespace

TEST(XmlEscape, KeepsTextAndUtf8AndEscapesMarkup) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(xml_escape("Kreuzung M\xc3\xbcnchen \xe2\x86\x92 \xf0\x9f\x9a\x97"),
            "Kreuzung M\xc3\xbcnchen \xe2\x86\x92 \xf0\x9f\x9a\x97");
  EXPECT_EQ(xml_escape("line\nnext\tcol"), "line\nnext\tcol");
}

// What XML 1.0 forbids even escaped becomes U+FFFD: one per forbidden character, one per byte
// that is no UTF-8.
TEST(XmlEscape, ReplacesWhatXmlForbids) {
  const std::string r = "\xef\xbf\xbd";
  EXPECT_EQ(xml_escape("a\xef\xbf\xbe"), "a" + r);  // U+FFFE
  EXPECT_EQ(xml_escape("a\xef\xbf\xbf"), "a" + r);  // U+FFFF
  EXPECT_EQ(xml_escape("\x1b]0;pwned\x07"), r + "]0;pwned" + r);
  EXPECT_EQ(xml_escape("\xed\xa0\x80"), r + r + r);  // a surrogate: no UTF-8
  EXPECT_EQ(xml_escape("\xff"), r);                  // no UTF-8
  EXPECT_EQ(xml_escape("\xc0\xaf"), r + r);          // overlong
  EXPECT_EQ(xml_escape("\xe2\x86"), r + r);          // truncated
  EXPECT_EQ(xml_escape("\xc2\x9b"), r);              // C1 CSI
}

TEST(JunitXml, IsWellFormedWhateverTheNames) {
  std::vector<CheckOutcome> outcomes(2);
  outcomes[0].name = "case \xef\xbf\xbe\xef\xbf\xbf \x01\x02 \xff";
  outcomes[1].name = "other";
  outcomes[1].status = CheckOutcome::Status::Failed;
  outcomes[1].message = "mismatch <\x1b[2J> \xed\xbf\xbf";
  const std::string xml = junit_xml("suite \xef\xbf\xbf", outcomes);
  EXPECT_TRUE(well_formed(xml)) << xml;
  EXPECT_EQ(xml.find("\xef\xbf\xbe"), std::string::npos);
  EXPECT_EQ(xml.find('\x1b'), std::string::npos);
  const std::string html = html_report("s\xef\xbf\xbf", outcomes);
  EXPECT_EQ(html.find("\xef\xbf\xbf"), std::string::npos);
  EXPECT_EQ(html.find('\x1b'), std::string::npos);
}

}  // namespace gw::check
