#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "../support/test_support.hpp"
#include "gw/output_file.hpp"

namespace gw {

namespace fs = std::filesystem;

TEST(OutputFile, APlantedLinkAtTheOldTemporaryNameIsNotFollowed) {
  const test::TempDir dir, outside;
  const std::string victim = outside.file("victim.txt");
  test::write_file(victim, "precious");
  // Writers used to open NAME.tmp by name: a link planted there sent the bytes elsewhere.
  for (const char* suffix : {".tmp", ".part", ".new"}) {
    fs::create_symlink(victim, dir.file(std::string("scene.gwscene.json") + suffix));
  }
  write_file_atomically(dir.file("scene.gwscene.json"), "new scene");
  EXPECT_EQ(test::read_file(victim), "precious");
  EXPECT_EQ(test::read_file(dir.file("scene.gwscene.json")), "new scene");
}

TEST(OutputFile, TemporariesOfAKilledRunAreRemovedOnceStale) {
  const test::TempDir dir;
  const std::string stale = dir.file(".out.csv.gwdebug-tmp-AbC123");
  const std::string fresh = dir.file(".out.csv.gwdebug-tmp-XyZ789");  // another run, writing now
  test::write_file(stale, "half");
  test::write_file(fresh, "half");
  fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::hours(2));
  write_file_atomically(dir.file("out.csv"), "a,b\n");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(fresh));
  EXPECT_EQ(test::read_file(dir.file("out.csv")), "a,b\n");
}

TEST(OutputFile, AnUnwritableFolderIsOneLineError) {
  test::expect_load_error([] { write_file_atomically("/nonexistent/dir/x.json", "{}"); }, "",
                          "cannot create a file beside it");
}

TEST(OutputFile, MoveAsideKeepsEveryEarlierCopy) {
  const test::TempDir dir;
  const std::string path = dir.file("s.bookmarks.json");
  test::write_file(path, "{broken");
  EXPECT_EQ(move_aside(path), path + ".corrupt-1");
  test::write_file(path, "{broken again");
  EXPECT_EQ(move_aside(path), path + ".corrupt-2");
  EXPECT_EQ(test::read_file(path + ".corrupt-1"), "{broken");
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace gw
