#include "progress_printer.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "hotbed/core/json_quote.h"
#include "hotbed/stats/frame_columns.h"

namespace hotbed::cli {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

namespace {

// The frame's columns (stats/frame_columns.h) as JSON members ",\"field\":value…", by their
// stream names; a column without a value yet (NaN: JSON has none) is left out.
std::string columns_json(const stats::FrameStats& f) {
  std::string out;
  char text[128];
  for (const stats::FrameColumn& column : stats::frame_columns()) {
    if (column.stream_field.empty()) continue;
    const auto value = column.get(f);
    if (!value) continue;
    if (std::holds_alternative<std::int64_t>(*value)) {
      std::snprintf(text, sizeof text, ",\"%.*s\":%lld",
                    static_cast<int>(column.stream_field.size()), column.stream_field.data(),
                    static_cast<long long>(std::get<std::int64_t>(*value)));
    } else if (std::isfinite(std::get<double>(*value))) {
      std::snprintf(text, sizeof text, ",\"%.*s\":%.9g",
                    static_cast<int>(column.stream_field.size()), column.stream_field.data(),
                    std::get<double>(*value));
    } else {
      continue;
    }
    out += text;
  }
  return out;
}

}  // namespace

ProgressPrinter::ProgressPrinter(bool json, std::FILE* out)
    : json_(json), live_(!json && isatty(fileno(out))), out_(out) {}

void ProgressPrinter::on_frame(const stats::FrameStats& f, const sim::Progress& p) {
  const double done = p.total_steps > 0 ? static_cast<double>(p.step) / p.total_steps : 1.0;
  const double remaining_steps = static_cast<double>(p.total_steps - p.step);
  if (json_) {
    std::fprintf(out_,
                 "{\"event\":\"frame\",\"phase\":\"%s\",\"total_steps\":%lld,"
                 "\"particle_steps_per_s\":%.4g%s}\n",
                 f.phase == 0 ? "SETTLING" : "RUNNING", static_cast<long long>(p.total_steps),
                 p.particle_steps_per_second, columns_json(f).c_str());
    std::fflush(out_);
    return;
  }
  // ETA from the measured rate of this run: steps still to do at the steps per second so far.
  double eta = 0.0;
  if (p.steps_this_run > 0 && p.wall_seconds > 0)
    eta = remaining_steps * p.wall_seconds / static_cast<double>(p.steps_this_run);
  constexpr int kBarWidth = 24;
  const int filled = static_cast<int>(std::lround(done * kBarWidth));
  std::string bar(filled, '#');
  bar.resize(kBarWidth, '.');
  std::fprintf(out_,
               "%s[%s] %5.1f%%  t=%.4f/%.4f s  ETA %s  %s  contacts %lld  agglomerates %lld "
               "(largest %lld, %lld spheres)  KE %.3g J",
               live_ ? "\r" : "", bar.c_str(), 100.0 * done, p.time, p.end_time,
               format_duration(eta).c_str(), f.phase == 0 ? "settling" : "running",
               static_cast<long long>(f.contacts), static_cast<long long>(f.agglomerate_count),
               static_cast<long long>(f.largest_agglomerate),
               static_cast<long long>(f.particles_in_agglomerates), f.kinetic_energy);
  if (f.bed && std::isfinite(f.bed->pressure_drop_ratio))
    std::fprintf(out_, "  dP/(W/A) %.3f  bubbles %.2f  bed %.4f m", f.bed->pressure_drop_ratio,
                 f.bed->bubble_fraction, f.bed->bed_height);
  if (f.defluidization) std::fprintf(out_, "  defluidization %.2f", f.defluidization->index);
  // Short on the live line, which must fit a terminal; `hotbed status` says it in full.
  if (f.forecast)
    std::fprintf(out_, "  defluidization in %.1f s (%.1f–%.1f)", f.forecast->expected,
                 f.forecast->low, f.forecast->high);
  if (live_) {
    std::fprintf(out_, "\033[K");
    line_open_ = true;
  } else {
    std::fprintf(out_, "\n");
  }
  std::fflush(out_);
}

void ProgressPrinter::on_log(const std::string& line) {
  close();
  if (json_) {
    std::fprintf(out_, "{\"event\":\"log\",\"line\":%s}\n", hotbed::json_quote(line).c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

void ProgressPrinter::on_alarm(const sim::Alarm& alarm) {
  close();
  if (json_) {
    std::fprintf(out_,
                 "{\"event\":\"alarm\",\"time_s\":%.6g,\"index\":%.4g,\"threshold\":%.4g,"
                 "\"message\":%s}\n",
                 alarm.time, alarm.index, alarm.threshold,
                 hotbed::json_quote(alarm.message).c_str());
    std::fflush(out_);
  } else {
    std::fprintf(stderr, "DEFLUIDIZATION ALARM: %s\n", alarm.message.c_str());
  }
}

void ProgressPrinter::close() {
  if (line_open_) std::fprintf(out_, "\n");
  line_open_ = false;
}

}  // namespace hotbed::cli
