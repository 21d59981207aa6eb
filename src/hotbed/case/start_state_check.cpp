#include "hotbed/case/start_state_check.h"

#include <cstdio>

#include "hotbed/case/case_loader.h"
#include "hotbed/case/to_params.h"

namespace hotbed::casefile {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

class Comparison {
 public:
  Comparison(const std::string& source_name, std::vector<FieldError>& errors)
      : source_(source_name), errors_(errors) {}

  void same(const std::string& field, double next, double source, const char* unit) {
    if (next == source) return;
    errors_.push_back({field, "is " + number(next) + unit + " but the start state (" + source_ +
                                  ") was made with " + number(source) + unit});
  }
  void same(const std::string& field, int next, int source, const char* unit) {
    same(field, static_cast<double>(next), static_cast<double>(source), unit);
  }
  void same(const std::string& field, bool next, bool source) {
    if (next == source) return;
    errors_.push_back({field, std::string("is ") + (next ? "true" : "false") +
                                  " but the start state (" + source_ + ") was made with " +
                                  (source ? "true" : "false")});
  }

 private:
  const std::string& source_;
  std::vector<FieldError>& errors_;
};

}  // namespace

std::vector<FieldError> check_start_state(const params::CaseParams& next,
                                          const params::CaseParams& source,
                                          const std::string& source_name) {
  std::vector<FieldError> errors;
  Comparison same(source_name, errors);
  const long long n_next = params::described_particles(next.insertion);
  const long long n_source = params::described_particles(source.insertion);
  if (n_next >= 0 && n_source >= 0 && n_next != n_source)
    errors.push_back({"particles", "describes " + std::to_string(n_next) +
                                       " spheres but the start state (" + source_name + ") holds " +
                                       std::to_string(n_source)});

  const params::GeometryParams& g = next.geometry;
  const params::GeometryParams& h = source.geometry;
  same.same("geometry.width_m", g.width, h.width, " m");
  same.same("geometry.thickness_m", g.thickness, h.thickness, " m");
  same.same("geometry.height_m", g.height, h.height, " m");
  same.same("geometry.walls.x_low", g.walls.x_low, h.walls.x_low);
  same.same("geometry.walls.x_high", g.walls.x_high, h.walls.x_high);
  same.same("geometry.walls.y_low", g.walls.y_low, h.walls.y_low);
  same.same("geometry.walls.y_high", g.walls.y_high, h.walls.y_high);
  same.same("geometry.walls.bottom", g.walls.bottom, h.walls.bottom);

  if (next.start_state.gas) {
    if (!source.gas.enabled)
      errors.push_back({"start_state.gas",
                        "is true but the start state (" + source_name + ") was made without gas"});
    same.same("gas.cells_x", next.gas.cells_x, source.gas.cells_x, "");
    same.same("gas.cells_y", next.gas.cells_y, source.gas.cells_y, "");
    same.same("gas.cells_z", next.gas.cells_z, source.gas.cells_z, "");
  }

  if (next.materials.size() != source.materials.size()) {
    errors.push_back({"materials", "lists " + std::to_string(next.materials.size()) +
                                       " materials but the start state (" + source_name +
                                       ") was made with " +
                                       std::to_string(source.materials.size())});
  } else {
    for (std::size_t m = 0; m < next.materials.size(); ++m)
      same.same("materials[" + std::to_string(m) + "].density_kg_per_m3", next.materials[m].density,
                source.materials[m].density, " kg/m³");
  }
  return errors;
}

std::vector<FieldError> check_start_state(const params::CaseParams& next,
                                          std::string_view source_case_json,
                                          const std::string& source_name) {
  std::vector<FieldError> problems;
  auto spec = parse_case(source_case_json, CaseFormat::kJson, source_name);
  if (spec.ok()) {
    std::vector<FieldError> ignored;  // the source ran: its own ranges were checked then
    return check_start_state(next, convert_case(*spec, {}, ignored), source_name);
  }
  return {{"start_state",
           "the case stored with " + source_name + " cannot be read: " + spec.error().message}};
}

}  // namespace hotbed::casefile
