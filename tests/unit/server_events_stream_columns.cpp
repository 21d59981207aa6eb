// The one list of a frame's scalar columns (stats/frame_columns.h) and the stream's StatsFrame:
// every column names a field of the right type, every scalar field of StatsFrame is a column
// (so neither can gain a statistic the other lacks), and a frame survives the trip through
// the stream.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "hotbed/stats/frame_columns.h"
#include "hotbed/v1/service.pb.h"
#include "server/events/stream_columns.h"

using namespace hotbed;
using google::protobuf::FieldDescriptor;

namespace {

// A frame of a case with gas and bridges, every column with a distinct value.
stats::FrameStats full_frame() {
  stats::FrameStats f;
  f.time = 1.5;
  f.step = 3000;
  f.phase = 1;
  f.contacts = 11;
  f.wall_contacts = 12;
  f.kinetic_energy = 1.3e-5;
  f.agglomerate_count = 14;
  f.particles_in_agglomerates = 15;
  f.largest_agglomerate = 16;
  f.mean_particle_temperature = 370.5;
  f.max_particle_temperature = 380.5;
  f.merge_energy_loss = 1.9e-9;
  f.elutriated_spheres = 20;
  f.elutriated_mass = 2.1e-6;
  f.bridges = 22;
  f.sintered_pairs = 23;
  f.gas_outlet_temperature = 390.5;
  f.inlet_superficial_velocity = 0.45;
  f.bed = stats::BedStats{310.0, 1.04, 0.065, 0.18, {}};
  f.defluidization = stats::Defluidization{0.1, 0.2, 0.3, 0.4, 0.27};
  f.defluidization->bottom_temperature = 381.4;
  f.forecast = stats::Forecast{6.0, 1.6, 14.7};
  return f;
}

}  // namespace

TEST(StreamColumns, EveryColumnNamesAStatsFrameFieldOfItsType) {
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    if (column.stream_field.empty()) continue;
    const FieldDescriptor* field =
        v1::StatsFrame::descriptor()->FindFieldByName(std::string(column.stream_field));
    ASSERT_TRUE(field) << column.stream_field;
    EXPECT_EQ(field->cpp_type(),
              column.integer ? FieldDescriptor::CPPTYPE_INT64 : FieldDescriptor::CPPTYPE_DOUBLE)
        << column.stream_field;
  }
}

TEST(StreamColumns, EveryScalarOfStatsFrameIsAColumn) {
  std::set<std::string> streamed;
  for (const stats::FrameColumn& column : stats::frame_columns())
    streamed.insert(std::string(column.stream_field));
  const auto* type = v1::StatsFrame::descriptor();
  for (int i = 0; i < type->field_count(); ++i) {
    const FieldDescriptor* f = type->field(i);
    if (f->is_repeated() || f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE ||
        f->cpp_type() == FieldDescriptor::CPPTYPE_ENUM)
      continue;  // histograms, profiles, progress; the phase enum
    EXPECT_TRUE(streamed.count(f->name())) << f->name() << " is in the proto but no column";
  }
}

TEST(StreamColumns, AFrameSurvivesTheStream) {
  const stats::FrameStats sent = full_frame();
  v1::StatsFrame message;
  server::set_stream_columns(sent, message);
  EXPECT_EQ(message.sintered_pairs(), 23);
  EXPECT_EQ(message.merge_energy_loss_j(), 1.9e-9);
  stats::FrameStats got;
  server::read_stream_columns(message, got);
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    if (column.stream_field.empty()) continue;
    const auto a = column.get(sent), b = column.get(got);
    ASSERT_TRUE(a && b) << column.name;
    EXPECT_EQ(stats::as_double(*a), stats::as_double(*b)) << column.name;
  }
}

TEST(StreamColumns, NoValueYetIsLeftUnset) {
  stats::FrameStats settling = full_frame();
  settling.bed->pressure_drop = std::numeric_limits<double>::quiet_NaN();
  settling.bed->pressure_drop_ratio = std::numeric_limits<double>::quiet_NaN();
  settling.defluidization.reset();
  settling.forecast.reset();
  v1::StatsFrame message;
  server::set_stream_columns(settling, message);
  EXPECT_FALSE(message.has_pressure_drop_pa());
  EXPECT_FALSE(message.has_defluidization_index());
  EXPECT_FALSE(message.has_defluidization_forecast_s()) << "NaN: no forecast, left unset";
  EXPECT_TRUE(message.has_bed_height_m());
  stats::FrameStats got;
  server::read_stream_columns(message, got);
  ASSERT_TRUE(got.bed);
  EXPECT_TRUE(std::isnan(got.bed->pressure_drop)) << "read back as no value yet";
  EXPECT_FALSE(got.defluidization);
  EXPECT_FALSE(got.forecast);
}
