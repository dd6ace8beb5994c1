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
  auto expect_error = [&](const std::string& text, const std::string& what) {
    std::ofstream(path) << text;
    try {
      load_bookmarks(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error("{", "not valid JSON");
  expect_error(R"({"bookmarks": 3})", "bookmarks: expected an array");
  expect_error(R"({"bookmarks": [{"frame": 1}]})", "bookmarks[0]");
  expect_error(R"({"bookmarks": [{"frame": 1, "flow_t": 2, "note": "", "parameters": {"K": 4,
      "tau": 8, "S": 2, "solver": "euler", "strategy": "radius", "graph": "star",
      "excluded": []}}]})",
               "flow_t not in [0, 1]");
  expect_error(R"({"bookmarks": [{"frame": 1, "flow_t": 1, "note": "", "parameters": {"K": 0,
      "tau": 8, "S": 2, "solver": "euler", "strategy": "radius", "graph": "star",
      "excluded": []}}]})",
               "K must be");
  // Numbers no field can hold (converting them was undefined behaviour; the fuzzer found 1e308).
  auto with_frame = [](const std::string& frame) {
    return R"({"bookmarks": [{"frame": )" + frame + R"(, "flow_t": 1e308, "note": "",
        "parameters": {"K": 4, "tau": 8, "S": 2, "solver": "euler", "strategy": "radius",
        "graph": "star", "excluded": []}}]})";
  };
  expect_error(with_frame("-1"), "bookmarks[0]: frame: expected an integer that fits, found -1");
  expect_error(with_frame("1"), "flow_t: expected a number that fits, found 1e+308");
  expect_error(R"({"bookmarks": [{"frame": 1, "flow_t": 1, "note": "", "parameters": {"K": 1e308,
      "tau": 8, "S": 2, "solver": "euler", "strategy": "radius", "graph": "star",
      "excluded": []}}]})",
               "K: expected an integer that fits, found 1e+308");
  expect_error(R"({"bookmarks": [{"frame": 1, "flow_t": 1, "note": "", "parameters": {"K": 4,
      "tau": 8, "S": 2, "solver": "euler", "strategy": "radius", "graph": "star",
      "excluded": [4, 1e308]}}]})",
               "excluded: expected track ids, found 1e+308");
  std::ofstream(path) << R"({"bookmarks": [{"frame": 1, "flow_t": 1, "note": "", "parameters":
      {"K": 4, "tau": 8, "S": 2, "solver": "euler", "strategy": "radius", "graph": "star",
      "excluded": [], "min_score": 2}}]})";
  try {
    load_bookmarks(path);
    ADD_FAILURE() << "no error for min_score 2";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": bookmarks[0]: min score must be in [0, 1]");
  }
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

}  // namespace gw::debug
