#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "../support/test_support.hpp"
#include "gw/safetensors.hpp"

namespace gw {

namespace {

// A safetensors file from a raw header text and a data section.
std::string raw_file(const std::string& header, const std::string& data) {
  std::string out(8, '\0');
  const std::uint64_t n = header.size();
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((n >> (8 * i)) & 0xff);
  return out + header + data;
}

std::string floats(std::initializer_list<float> v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

}  // namespace

TEST(SafeTensors, WriteThenReadAllDtypes) {
  test::TempDir dir;
  const std::vector<float> a = {1, 2, 3, 4, 5, 6};
  SafeTensorsWriter w;
  w.add("a", DType::F32, {2, 3}, a);
  w.add("b", DType::F16, {6}, a);
  w.add("c", DType::BF16, {3, 2}, a);
  w.add("empty", DType::F32, {0, 4}, {});
  w.set_metadata("config", "{\"C\": 8}");
  w.write(dir.file("t.safetensors"));

  const auto st = SafeTensorsFile::open(dir.file("t.safetensors"));
  ASSERT_EQ(st.tensors().size(), 4u);
  EXPECT_EQ(st.metadata().at("config"), "{\"C\": 8}");
  for (const char* name : {"a", "b", "c"}) {
    const TensorView* t = st.find(name);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->numel(), 6u);
    EXPECT_EQ(t->to_floats(), a) << name;
  }
  EXPECT_EQ(st.find("a")->shape_string(), "[2, 3]");
  EXPECT_EQ(st.find("empty")->numel(), 0u);
  EXPECT_EQ(st.find("missing"), nullptr);
  // The header is padded to a multiple of 8 bytes, as the reference implementation does.
  const std::string bytes = test::read_file(dir.file("t.safetensors"));
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  EXPECT_EQ(n % 8, 0u);
}

TEST(SafeTensors, FindsNonFiniteValues) {
  test::TempDir dir;
  SafeTensorsWriter w;
  w.add("x", DType::F16, {3}, std::vector<float>{1, std::numeric_limits<float>::infinity(), 0});
  w.write(dir.file("t.safetensors"));
  const auto st = SafeTensorsFile::open(dir.file("t.safetensors"));
  EXPECT_EQ(st.find("x")->first_non_finite(), 1u);
}

struct BadFileCase {
  const char* name;
  std::string bytes;
  const char* field;
  const char* message;
};

class SafeTensorsBadFile : public ::testing::TestWithParam<BadFileCase> {};

TEST_P(SafeTensorsBadFile, IsRejectedWithAClearError) {
  test::TempDir dir;
  const std::string path = dir.file("bad.safetensors");
  test::write_file(path, GetParam().bytes);
  test::expect_load_error([&] { SafeTensorsFile::open(path); }, GetParam().field,
                          GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SafeTensorsBadFile,
    ::testing::Values(
        BadFileCase{"short", "abc", "header", "too short"},
        BadFileCase{"header_past_end", raw_file("{}", "").substr(0, 8) + "{", "header",
                    "exceeds the file size"},
        BadFileCase{"not_json", raw_file("{nope", ""), "header", "not valid JSON"},
        BadFileCase{"not_object", raw_file("[1,2]", ""), "header", "expected a JSON object"},
        BadFileCase{"unknown_dtype",
                    raw_file(R"({"x":{"dtype":"F64","shape":[1],"data_offsets":[0,8]}})",
                             std::string(8, '\0')),
                    "tensor 'x'.dtype", "expected F32, F16 or BF16"},
        BadFileCase{
            "negative_shape",
            raw_file(R"({"x":{"dtype":"F32","shape":[-1],"data_offsets":[0,4]}})", floats({1})),
            "tensor 'x'.shape", "non-negative"},
        BadFileCase{
            "offsets_past_end",
            raw_file(R"({"x":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", floats({1})),
            "tensor 'x'.data_offsets", "past the data section"},
        BadFileCase{
            "offsets_reversed",
            raw_file(R"({"x":{"dtype":"F32","shape":[0],"data_offsets":[4,0]}})", floats({1})),
            "tensor 'x'.data_offsets", "is after end"},
        BadFileCase{
            "size_mismatch",
            raw_file(R"({"x":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", floats({1, 2})),
            "tensor 'x'", "needs 12"},
        BadFileCase{"overlap",
                    raw_file(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                             R"("b":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})",
                             floats({1, 2, 3})),
                    "data_offsets", "overlaps"},
        BadFileCase{"metadata_not_string", raw_file(R"({"__metadata__":{"k":1}})", ""),
                    "__metadata__.k", "expected a string"},
        BadFileCase{"missing_offsets",
                    raw_file(R"({"x":{"dtype":"F32","shape":[1]}})", floats({1})),
                    "tensor 'x'.data_offsets", "expected [begin, end]"},
        BadFileCase{
            "huge_shape",
            raw_file(
                R"({"x":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,4]}})",
                floats({1})),
            "tensor 'x'.shape", "too many elements"}),
    [](const auto& info) { return info.param.name; });

TEST(SafeTensors, MissingFileNamesThePath) {
  test::expect_load_error([] { SafeTensorsFile::open("/nonexistent/x.safetensors"); }, "",
                          "cannot open");
}

TEST(SafeTensors, TruncatedAtEveryLengthIsAnErrorNotACrash) {
  test::TempDir dir;
  SafeTensorsWriter w;
  w.add("a", DType::F32, {4}, std::vector<float>{1, 2, 3, 4});
  w.add("b", DType::BF16, {2}, std::vector<float>{1, 2});
  w.write(dir.file("full.safetensors"));
  const std::string full = test::read_file(dir.file("full.safetensors"));
  for (std::size_t n = 0; n < full.size(); ++n) {
    test::write_file(dir.file("cut.safetensors"), full.substr(0, n));
    EXPECT_THROW(SafeTensorsFile::open(dir.file("cut.safetensors")), LoadError) << "length " << n;
  }
}

}  // namespace gw
