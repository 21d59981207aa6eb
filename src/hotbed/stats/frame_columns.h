#pragma once
// The scalar statistics of a stats frame, listed once. results.h5 /timeseries/NAME, the
// stream's StatsFrame field (service.proto) and the CLI's JSON lines all take their columns
// from this list, so a statistic added here reaches all three, and none can drift from the
// others. Each column reads its value from a FrameStats and writes it back (for a frame that
// came from the stream).
//
// Presence: a column that does not apply to the case (ΔP without gas, bridges without them)
// has no value; one that applies but has none yet (ΔP while the gas is still off, the
// defluidization index before gas-on) is NaN in results.h5 and absent from the stream.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "hotbed/stats/frame_stats.h"

namespace hotbed::stats {

/// A column's value: float64, or int64 for a count.
using ColumnValue = std::variant<double, std::int64_t>;

struct FrameColumn {
  std::string_view name;          ///< /timeseries/NAME
  std::string_view stream_field;  ///< StatsFrame field and CLI JSON key; empty: not streamed
  bool integer;                   ///< int64 (a count) rather than float64
  std::function<std::optional<ColumnValue>(const FrameStats&)> get;
  std::function<void(FrameStats&, ColumnValue)> set;
};

/// Every column, in the order results.h5 and the JSON lines list them.
std::span<const FrameColumn> frame_columns();

/// The value as a double (counts converted).
inline double as_double(const ColumnValue& v) {
  return std::holds_alternative<double>(v) ? std::get<double>(v)
                                           : static_cast<double>(std::get<std::int64_t>(v));
}

}  // namespace hotbed::stats
