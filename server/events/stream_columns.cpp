#include "server/events/stream_columns.h"

#include <cmath>
#include <string>

#include "hotbed/stats/frame_columns.h"

namespace hotbed::server {

void set_stream_columns(const stats::FrameStats& frame, v1::StatsFrame& out) {
  const auto* type = out.GetDescriptor();
  const auto* reflection = out.GetReflection();
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    if (column.stream_field.empty()) continue;
    const auto value = column.get(frame);
    if (!value) continue;
    const auto* field = type->FindFieldByName(std::string(column.stream_field));
    if (!field) continue;  // stream_columns_cover_the_proto (unit test) keeps this from happening
    if (std::holds_alternative<std::int64_t>(*value)) {
      reflection->SetInt64(&out, field, std::get<std::int64_t>(*value));
    } else if (std::isfinite(std::get<double>(*value))) {  // NaN: none yet, left unset
      reflection->SetDouble(&out, field, std::get<double>(*value));
    }
  }
}

void read_stream_columns(const v1::StatsFrame& in, stats::FrameStats& frame) {
  const auto* type = in.GetDescriptor();
  const auto* reflection = in.GetReflection();
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    if (column.stream_field.empty()) continue;
    const auto* field = type->FindFieldByName(std::string(column.stream_field));
    if (!field || (field->has_presence() && !reflection->HasField(in, field))) continue;
    if (column.integer)
      column.set(frame, reflection->GetInt64(in, field));
    else
      column.set(frame, reflection->GetDouble(in, field));
  }
  frame.phase = in.phase() == v1::RUN_PHASE_SETTLING ? 0 : 1;
}

}  // namespace hotbed::server
