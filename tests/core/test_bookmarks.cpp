#include <gtest/gtest.h>

#include <fstream>

#include "../support/test_support.hpp"
#include "gw/debug/bookmarks.hpp"
#include "gw/load_error.hpp"

namespace gw::debug {

TEST(Bookmarks, PathSitsBesideTheScene) {
  EXPECT_EQ(bookmarks_path_for("/a/b/cut_in.gwscene.json"), "/a/b/cut_in.bookmarks.json");
  EXPECT_EQ(bookmarks_path_for("x.json"), "x.json.bookmarks.json");
}

TEST(Bookmarks, RoundTripAndMissingFile) {
  const test::TempDir dir;
  const std::string path = dir.file("cut_in.bookmarks.json");
  EXPECT_TRUE(load_bookmarks(path).empty());
  Bookmark a;
  a.frame = 12;
  a.flow_t = 0.5f;
  a.note = "cut-in ignored";
  a.settings.K = 4;
  a.settings.tau = 6.5f;
  a.settings.solver = model::Solver::Heun;
  a.settings.excluded = {7, 9};
  a.settings.ignore_static = true;
  a.settings.min_score = 0.25f;
  Bookmark b;
  b.frame = 3;
  save_bookmarks(path, {a, b});
  const auto back = load_bookmarks(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], a);
  EXPECT_EQ(back[1], b);
}

TEST(Bookmarks, MalformedFilesNameTheField) {
  const test::TempDir dir;
  const std::string path = dir.file("bad.bookmarks.json");
  auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_bookmarks(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto expect_error = [&](const std::string& text, const std::string& what) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  // The whole one-line message: the file, the bookmark, the field.
  auto expect_message = [&](const std::string& text, const std::string& message) {
    EXPECT_EQ(error_of(text), path + ": bookmarks[0]: " + message);
  };
  expect_error("{", "not valid JSON");
  expect_error(R"({"bookmarks": 3})", "bookmarks: expected an array");
  expect_error(R"({"bookmarks": [{"frame": 1}]})", "bookmarks[0]");
  // One bookmark, valid but for the values given (texts as they stand in the file).
  struct Fields {
    std::string frame = "1", flow_t = "1", K = "4", excluded = "", extra = "";
  };
  auto bookmark = [](const Fields& f) {
    return R"({"bookmarks": [{"frame": )" + f.frame + R"(, "flow_t": )" + f.flow_t +
           R"(, "note": "", "parameters": {"K": )" + f.K +
           R"(, "tau": 8, "S": 2, "solver": "euler", "strategy": "radius", "graph": "star",
           "excluded": [)" +
           f.excluded + "]" + f.extra + "}}]}";
  };
  expect_error(bookmark({.flow_t = "2"}), "flow_t not in [0, 1]");
  expect_error(bookmark({.K = "0"}), "K must be");
  // Numbers no field can hold (converting them was undefined behaviour; the fuzzer found 1e308).
  expect_message(bookmark({.frame = "-1"}), "frame: expected an integer that fits, found -1");
  expect_message(bookmark({.flow_t = "1e308"}),
                 "flow_t: expected a number that fits, found 1e+308");
  expect_message(bookmark({.K = "1e308"}), "K: expected an integer that fits, found 1e+308");
  expect_message(bookmark({.excluded = "4, 1e308"}), "excluded: expected track ids, found 1e+308");
  expect_message(bookmark({.extra = R"(, "min_score": 2)"}), "min score must be in [0, 1]");
}

TEST(Bookmarks, AnUnreadableFileIsKeptBeforeNewBookmarksReplaceIt) {
  const test::TempDir dir;
  const std::string path = dir.file("cut_in.bookmarks.json");
  test::write_file(path, "{\"bookmarks\": [ {\"frame\": 3,");  // the user's, damaged
  EXPECT_THROW(load_bookmarks(path), LoadError);
  Bookmark b;
  b.frame = 7;
  EXPECT_EQ(save_bookmarks_keeping_unreadable(path, {b}), path + ".corrupt-1");
  EXPECT_EQ(test::read_file(path + ".corrupt-1"), "{\"bookmarks\": [ {\"frame\": 3,");
  ASSERT_EQ(load_bookmarks(path).size(), 1u);
  EXPECT_EQ(save_bookmarks_keeping_unreadable(dir.file("none.bookmarks.json"), {b}), "");
}

// A newer gwdebug's file (another version, fields this one does not know) is refused, so that
// the panel never rewrites it without them; so is one with more bookmarks than the panel keeps.
TEST(Bookmarks, FilesOfANewerVersionOrTooManyAreRefused) {
  const test::TempDir dir;
  const std::string path = dir.file("new.bookmarks.json");
  auto field_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_bookmarks(path);
    } catch (const LoadError& e) {
      return e.field() + ": " + e.message();
    }
    return std::string("loaded");
  };
  const std::string one = R"({"frame": 1, "flow_t": 1, "note": "", "parameters": {}})";
  EXPECT_EQ(field_of(R"({"version": 1, "bookmarks": [)" + one + "]}"), "loaded");
  EXPECT_EQ(field_of(R"({"bookmarks": [)" + one + "]}"), "loaded");  // before versions
  EXPECT_NE(field_of(R"({"version": 2, "bookmarks": []})").find("version: expected 1 to 1"),
            std::string::npos);
  EXPECT_EQ(field_of(R"({"version": 1, "folders": [], "bookmarks": []})"),
            "folders: unknown field");
  EXPECT_EQ(field_of(R"({"version": 1, "bookmarks": [{"frame": 1, "flow_t": 1, "note": "",
            "parameters": {}, "color": "red"}]})"),
            "bookmarks[0].color: unknown field");
  // The count is checked before any bookmark is read: placeholders will do.
  std::string many = R"({"version": 1, "bookmarks": [0)";
  for (std::size_t i = 0; i < kMaxBookmarks; ++i) many += ",0";
  EXPECT_EQ(field_of(many + "]}"), "bookmarks: expected at most 10000 bookmarks, found 10001");
  std::vector<Bookmark> too_many(kMaxBookmarks + 1);
  EXPECT_THROW(save_bookmarks(path, too_many), std::runtime_error);
}

}  // namespace gw::debug
