// Log-spaced histograms: edges, every value counted once, the clamping at both ends.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "hotbed/stats/log_histogram.h"

using namespace hotbed::stats;

TEST(LogHistogram, EdgesAreLogSpaced) {
  const auto e = log_bin_edges(1e-6, 1e2, 8);
  ASSERT_EQ(e.size(), 9u);
  EXPECT_DOUBLE_EQ(e.front(), 1e-6);
  EXPECT_DOUBLE_EQ(e.back(), 1e2);
  EXPECT_NEAR(e[1], 1e-5, 1e-18);
  for (std::size_t k = 1; k + 1 < e.size(); ++k) EXPECT_NEAR(e[k + 1] / e[k], 10.0, 1e-9);
}

TEST(LogHistogram, CountsEveryValueInItsBinAndClampsTheEnds) {
  const auto e = log_bin_edges(1e-3, 1.0, 3);  // 1e-3, 1e-2, 1e-1, 1
  const std::vector<double> v{5e-3, 5e-3, 2e-2, 0.5, 1e-7, 0.0, 30.0, 1e-2};
  const auto c = log_histogram(v, e);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], 4);  // 5e-3 twice, below the range, zero
  EXPECT_EQ(c[1], 2);  // 2e-2 and the edge 1e-2 (a bin holds its lower edge)
  EXPECT_EQ(c[2], 2);  // 0.5 and above the range
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), std::int64_t{0}),
            static_cast<std::int64_t>(v.size()));
}
