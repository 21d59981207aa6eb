#include "hotbed/stats/log_histogram.h"

#include <algorithm>
#include <cmath>

namespace hotbed::stats {

std::vector<double> log_bin_edges(double lo, double hi, int bins) {
  std::vector<double> edges(bins + 1);
  const double step = std::log(hi / lo) / bins;
  for (int k = 0; k <= bins; ++k) edges[k] = lo * std::exp(step * k);
  edges[0] = lo;
  edges[bins] = hi;
  return edges;
}

std::vector<std::int64_t> log_histogram(std::span<const double> values,
                                        const std::vector<double>& edges) {
  const int bins = static_cast<int>(edges.size()) - 1;
  std::vector<std::int64_t> counts(std::max(bins, 0), 0);
  if (bins < 1) return counts;
  for (double v : values) {
    const auto above = std::upper_bound(edges.begin(), edges.end(), v) - edges.begin();
    counts[std::clamp(static_cast<int>(above) - 1, 0, bins - 1)] += 1;
  }
  return counts;
}

}  // namespace hotbed::stats
