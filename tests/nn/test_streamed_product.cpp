// multiply_streamed against Eigen's product: every row-block size and column tail, blocks of a
// padded weight, one and two threads.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "gw/nn/linear.hpp"
#include "gw/nn/streamed_product.hpp"

namespace gw {

namespace {

using nn::Mat;

double max_abs_diff(const Mat& a, const Mat& b) {
  return static_cast<double>((a - b).cwiseAbs().maxCoeff());
}

}  // namespace

TEST(StreamedProduct, MatchesEigenForEveryRowCountAndColumnTail) {
  const nn::ProductKernel chosen = nn::product_kernel();
  for (const nn::ProductKernel kernel :
       {nn::ProductKernel::Sse2, nn::ProductKernel::Avx2, nn::ProductKernel::Avx512}) {
    if (!nn::cpu_supports(kernel)) {
      std::printf("this CPU has no %s: that kernel is not checked\n",
                  std::string(nn::to_string(kernel)).c_str());
      continue;
    }
    nn::set_product_kernel(kernel);
    for (int threads : {1, 2}) {
      Eigen::setNbThreads(threads);
      for (Eigen::Index rows : {0, 1, 2, 3, 4, 5, 7, 8, 9, 17, 300}) {
        for (Eigen::Index out : {1, 15, 16, 25, 33, 64, 100, 259}) {
          for (Eigen::Index in : {1, 7, 258}) {
            SCOPED_TRACE(testing::Message()
                         << nn::to_string(kernel) << ", " << threads << " thread(s), x [" << rows
                         << ", " << in << "], W [" << out << ", " << in << "]");
            const Mat x = Mat::Random(rows, in), w = Mat::Random(out, in);
            const Mat wt = nn::transposed_padded(w);
            ASSERT_EQ(wt.rows(), in);
            ASSERT_GE(wt.cols(), out + nn::kProductLanes - 1);
            EXPECT_TRUE((wt.rightCols(wt.cols() - out).array() == 0).all());
            Mat y = Mat::Constant(rows, out, 1e9f);
            nn::multiply_streamed(x, wt, y);
            const Mat want = x * w.transpose();
            if (rows > 0) {
              EXPECT_LE(max_abs_diff(y, want), 1e-4 * static_cast<double>(in));
            }
          }
        }
      }
    }
  }
  nn::set_product_kernel(chosen);
  Eigen::setNbThreads(1);
}

// Blocks as the attention and the split first layers use them: columns from the middle of a
// padded transpose (the kernel may read past the block, never past the matrix), rows from any
// offset, and an output that is itself a block of a wider matrix.
TEST(StreamedProduct, BlocksOfAPaddedWeightAndOfTheOutput) {
  const Eigen::Index C = 20;
  const Mat w = Mat::Random(3 * C, 2 * C), x = Mat::Random(6, C);
  const Mat wt = nn::transposed_padded(w);
  for (Eigen::Index part = 0; part < 3; ++part) {
    Mat y(6, C);
    nn::multiply_streamed(x, wt.block(C, part * C, C, C), y);
    const Mat want = x * w.block(part * C, C, C, C).transpose();
    EXPECT_LE(max_abs_diff(y, want), 1e-4) << "part " << part;
  }
  Mat wide = Mat::Zero(6, 3 * C + 5);
  nn::multiply_streamed(x, wt.topRows(C), wide.middleCols(2, 3 * C));
  EXPECT_LE(max_abs_diff(wide.middleCols(2, 3 * C), x * w.leftCols(C).transpose()), 1e-4);
  EXPECT_TRUE((wide.leftCols(2).array() == 0).all());
  EXPECT_TRUE((wide.rightCols(3).array() == 0).all()) << "wrote past the output block";
}

TEST(StreamedProduct, LinearWithASharedRowEqualsTheConcatenatedInput) {
  nn::Linear l{Mat::Random(12, 10), nn::Vec::Random(12), {}};
  l.prepare();
  const Mat x = Mat::Random(5, 6), s = Mat::Random(1, 4);
  for (bool s_first : {true, false}) {
    Mat joined(5, 10);
    joined.leftCols(s_first ? 4 : 6) = s_first ? s.replicate(5, 1) : x;
    joined.rightCols(s_first ? 6 : 4) = s_first ? x : s.replicate(5, 1);
    Mat want, shared, got;
    l.forward(joined, want);
    l.forward_with_shared(x, s, s_first, shared, got);
    EXPECT_LE(max_abs_diff(got, want), 1e-5) << (s_first ? "s first" : "s last");
  }
}

}  // namespace gw
