#include "hotbed/particles/placement_check.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <sstream>

#include "hotbed/particles/sphere_cell_grid.h"

namespace hotbed::particles {
namespace {

std::string metres(double value) {
  std::ostringstream s;
  s << value << " m";
  return s.str();
}

Error placement_error(const SphereNamer& name, std::size_t i, const std::string& reason) {
  const FieldError where = name(i);
  const std::string message = where.message == where.field ? reason : where.message + ": " + reason;
  return Error{where.field + ": " + message, {{where.field, message}}};
}

// The first rule of the header sphere i breaks on its own (bed and walls); empty: none.
std::string single_sphere_problem(const ParticleStore& s, std::size_t i,
                                  const params::GeometryParams& g) {
  const Vec3& x = s.position[i];
  const double r = s.radius[i];
  const double d = 2.0 * r;
  const double tol = kPlacementOverlapTolerance * d;
  const std::array<double, 3> extent{g.width, g.thickness, g.height};
  const std::array<const char*, 3> axis{"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const bool outside =
        a == 2 ? !(x[a] >= 0.0 && x[a] < extent[a]) : !(x[a] >= 0.0 && x[a] <= extent[a]);
    if (outside)
      return std::string("centre ") + axis[a] + " = " + metres(x[a]) + " is outside the bed (" +
             axis[a] + " from 0 to " + metres(extent[a]) + (a == 2 ? ", below the outlet)" : ")");
  }
  if (g.walls.y_low && g.walls.y_high && d > g.thickness * (1.0 + kPlacementOverlapTolerance))
    return "diameter " + metres(d) + " does not fit between the front and back plates, " +
           metres(g.thickness) + " apart";
  struct Plane {
    bool on;
    double distance;
    const char* wall;
  };
  const std::array<Plane, 5> planes{
      Plane{g.walls.x_low, x.x(), "side wall x = 0"},
      Plane{g.walls.x_high, g.width - x.x(), "side wall x = width"},
      Plane{g.walls.y_low, x.y(), "front plate y = 0"},
      Plane{g.walls.y_high, g.thickness - x.y(), "back plate y = thickness"},
      Plane{g.walls.bottom, x.z(), "distributor z = 0"}};
  for (const Plane& p : planes)
    if (p.on && r - p.distance > tol)
      return "overlaps the " + std::string(p.wall) + " by " + metres(r - p.distance) +
             " (more than " + metres(tol) + ", 1 % of its diameter)";
  return {};
}

}  // namespace

Status check_placement(const ParticleStore& s, const params::GeometryParams& g,
                       const SphereNamer& name) {
  const std::size_t n = s.size();
  if (n == 0)
    return Error{"particles: the list holds no sphere", {{"particles", "holds no sphere"}}};
  double d_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (const std::string problem = single_sphere_problem(s, i, g); !problem.empty())
      return placement_error(name, i, problem);
    d_max = std::max(d_max, 2.0 * s.radius[i]);
  }
  // Every pair closer than the larger diameter, through a grid of cells at least that wide.
  SphereCellGrid grid(Vec3::Zero(), Vec3(g.width, g.thickness, g.height), d_max, n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t other = n;
    double overlap = 0.0;
    grid.visit_near(s.position[i], [&](std::int32_t j) {
      const double reach = s.radius[i] + s.radius[static_cast<std::size_t>(j)];
      const double delta = reach - (s.position[i] - s.position[static_cast<std::size_t>(j)]).norm();
      const double d_min = 2.0 * std::min(s.radius[i], s.radius[static_cast<std::size_t>(j)]);
      if (delta <= kPlacementOverlapTolerance * d_min) return true;
      other = static_cast<std::size_t>(j);
      overlap = delta;
      return false;
    });
    if (other < n)
      return placement_error(name, i,
                             "overlaps " + name(other).message + " by " + metres(overlap) +
                                 " (more than 1 % of the smaller diameter)");
    grid.insert(static_cast<std::int32_t>(i), s.position[i]);
  }
  return {};
}

}  // namespace hotbed::particles
