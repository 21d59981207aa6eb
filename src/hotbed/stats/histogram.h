#pragma once
// One histogram of a stats frame, as results.h5 /distributions/ and the stream's StatsFrame hold
// it: counts[k] values fell between edges[k] and edges[k + 1].

#include <cstdint>
#include <vector>

namespace hotbed::stats {

struct Histogram {
  std::vector<double> edges;         ///< counts.size() + 1, increasing; the unit is the quantity's
  std::vector<std::int64_t> counts;  ///< [-]
};

}  // namespace hotbed::stats
