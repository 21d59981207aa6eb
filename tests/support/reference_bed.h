#pragma once
// The reference bed of PHYSICS.md §1 (2500 × 1.0 mm + 2500 × 0.8 mm PE spheres in the
// 0.06 × 0.001 × 0.24 m bed), placed at random and settled under gravity with DEM only.

#include <algorithm>

#include "hotbed/particles/insertion.h"
#include "hotbed/stats/frame_stats.h"
#include "two_body_setup.h"

namespace hotbed::test_support {

struct SettledBed {
  double height = 0.0;  ///< twice the mean centre height [m]
  double top = 0.0;     ///< highest sphere centre [m]
  double kinetic_energy = 0.0;
  double contacts_per_sphere = 0.0;
  bool inside = true;  ///< every sphere within the side walls and above the plate
};

/// Inserts the bed below `fill_height` [m] and settles it for `duration` [s] at `dt` [s].
inline SettledBed settle_reference_bed(double dt, double duration, double fill_height) {
  params::CaseParams p = dem_only_case();
  p.seed = 2024;
  p.insertion.species = {{2500, 1.0e-3, 0, 368.15}, {2500, 0.8e-3, 0, 368.15}};
  p.insertion.region_min = Vec3(0.0, 0.0, 0.0);
  p.insertion.region_max = Vec3(0.06, 0.001, fill_height);
  p.numerics.dem_time_step = dt;
  auto s = make_state(p);
  SettledBed bed;
  if (!particles::insert_particles(p, s.particles).ok()) return bed;
  sim::DemStepper stepper(p, 2);
  stepper.prepare(s);
  const long steps = static_cast<long>(duration / dt);
  for (long k = 0; k < steps; ++k) stepper.step(s);
  double z_sum = 0.0;
  for (const Vec3& x : s.particles.position) {
    z_sum += x.z();
    bed.top = std::max(bed.top, x.z());
    bed.inside = bed.inside && x.x() >= 0.0 && x.x() <= 0.06 && x.z() >= 0.0;
  }
  const double n = static_cast<double>(s.particles.size());
  bed.height = 2.0 * z_sum / n;
  const auto frame = stats::compute_frame_stats(s.particles, s.pairs, s.walls, 2);
  bed.kinetic_energy = frame.kinetic_energy;
  bed.contacts_per_sphere = 2.0 * static_cast<double>(frame.contacts) / n;
  return bed;
}

}  // namespace hotbed::test_support
