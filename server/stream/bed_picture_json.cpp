#include "server/stream/bed_picture_json.h"

#include <cmath>
#include <cstdio>
#include <span>

namespace hotbed::server {
namespace {

// `"name": [v0, v1, …]` with each value printed by `format` (after scaling).
template <typename T>
void append_array(std::string& out, const char* name, std::span<const T> values, double scale,
                  const char* format) {
  out += ", \"";
  out += name;
  out += "\": [";
  char text[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = static_cast<double>(values[i]) * scale;
    if (i > 0) out += ',';
    if (!std::isfinite(v)) {  // JSON has no NaN
      out += "null";
      continue;
    }
    std::snprintf(text, sizeof text, format, v);
    out += text;
  }
  out += ']';
}

}  // namespace

std::string bed_picture_json(const sim::BedPicture& p) {
  std::string out;
  out.reserve(p.x.size() * 32 + 128);
  char head[128];
  std::snprintf(head, sizeof head, "{\"time_s\": %.6g, \"width_mm\": %.6g, \"height_mm\": %.6g",
                p.time, 1e3 * p.width, 1e3 * p.height);
  out += head;
  append_array<float>(out, "x", p.x, 1e3, "%.3f");
  append_array<float>(out, "z", p.z, 1e3, "%.3f");
  append_array<float>(out, "r", p.radius, 1e3, "%.4f");
  append_array<float>(out, "t", p.temperature, 1.0, "%.2f");
  append_array<std::int32_t>(out, "size", p.body_size, 1.0, "%.0f");
  out += '}';
  return out;
}

}  // namespace hotbed::server
