#pragma once
// The scalar statistics of a stats frame between FrameStats and the stream's StatsFrame, by
// the one column list of stats/frame_columns.h: the worker writes them into each streamed
// frame, the CLI reads them back for its display. A StatsFrame field is found by the column's
// stream_field name; a NaN (no value yet) is left unset.

#include "hotbed/stats/frame_stats.h"
#include "hotbed/v1/service.pb.h"

namespace hotbed::server {

/// Sets every streamed column of `frame` that has a value in `out`.
void set_stream_columns(const stats::FrameStats& frame, v1::StatsFrame& out);

/// Sets the columns of `frame` that `in` carries, and the phase.
void read_stream_columns(const v1::StatsFrame& in, stats::FrameStats& frame);

}  // namespace hotbed::server
