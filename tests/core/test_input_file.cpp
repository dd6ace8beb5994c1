#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/test_support.hpp"
#include "gw/input_file.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene_io.hpp"

namespace gw {

TEST(InputFile, FifosAndFoldersAreRefusedWithoutBlocking) {
  const test::TempDir dir;
  const std::string fifo = dir.file("pipe.gwscene.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO nobody writes to would block a plain open forever; this returns at once.
  test::expect_load_error([&] { load_scene(fifo); }, "", "expected a regular file, found a FIFO");
  test::expect_load_error([&] { SafeTensorsFile::open(fifo); }, "", "a FIFO");
  std::filesystem::create_directories(dir.file("folder.safetensors"));
  test::expect_load_error([&] { SafeTensorsFile::open(dir.file("folder.safetensors")); }, "",
                          "found a folder");
}

TEST(InputFile, SymlinkLoopAndMissingFileSayWhat) {
  const test::TempDir dir;
  std::filesystem::create_symlink(dir.file("b"), dir.file("a"));
  std::filesystem::create_symlink(dir.file("a"), dir.file("b"));
  test::expect_load_error([&] { load_scene(dir.file("a")); }, "", "a loop of symbolic links");
  test::expect_load_error([&] { load_scene(dir.file("none.gwscene.json")); }, "",
                          "No such file or directory");
}

TEST(InputFile, SizeIsCheckedBeforeReading) {
  const test::TempDir dir;
  const std::string big = dir.file("sparse.gwscene.json");
  { std::ofstream f(big); }
  std::filesystem::resize_file(big, kMaxJsonFileBytes + 1);  // sparse: no disk used
  test::expect_load_error([&] { load_scene(big); }, "", "more than the 256 MiB");
}

TEST(InputFile, BytesStayWhenTheFileIsTruncatedUnderneath) {
  const test::TempDir dir;
  const std::string path = dir.file("t.bin");
  test::write_file(path, std::string(1 << 20, 'x'));
  const auto bytes = FileBytes::read(path, kMaxBinaryFileBytes);
  ::truncate(path.c_str(), 0);  // another process re-imports into the same folder
  ASSERT_EQ(bytes->size(), 1u << 20);
  EXPECT_EQ(bytes->data()[(1 << 20) - 1], 'x');  // a shrunk mapping would be SIGBUS here
}

}  // namespace gw
