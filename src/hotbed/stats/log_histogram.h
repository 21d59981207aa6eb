#pragma once
// Histograms on log-spaced bins, for the force and contact-time distributions of PHYSICS.md §7
// (the paper's Figs. 5 and 6): `bins` bins between `lo` and `hi`, edges lo · (hi/lo)^(k/bins).
// Values below lo count in the first bin and values above hi in the last, so every value is
// counted; non-positive values (a contact of zero duration) count in the first bin.

#include <cstdint>
#include <span>
#include <vector>

namespace hotbed::stats {

/// Ranges of the distributions (DESIGN.md §4 /distributions/).
inline constexpr double kForceLow = 1e-9;             ///< [N]
inline constexpr double kForceHigh = 1.0;             ///< [N]
inline constexpr double kContactTimeLow = 1e-6;       ///< [s]
inline constexpr double kContactTimeHigh = 1e2;       ///< [s]
inline constexpr double kAgglomerateMassLow = 1e-7;   ///< [kg], below one 0.8 mm sphere
inline constexpr double kAgglomerateMassHigh = 1e-3;  ///< [kg], the whole reference bed

/// bins + 1 log-spaced edges from lo to hi (lo > 0, hi > lo, bins ≥ 1).
std::vector<double> log_bin_edges(double lo, double hi, int bins);

/// Counts of `values` in the bins of `edges` (edges.size() − 1 bins), clamped as above.
std::vector<std::int64_t> log_histogram(std::span<const double> values,
                                        const std::vector<double>& edges);

}  // namespace hotbed::stats
