// The plate pass of sim/plate_walls.h, compiled once per instruction set like the pair batch
// kernel (pair_batch_kernel.cpp: the same flags, its own namespace HOTBED_ISA_NAMESPACE). The
// loop body has no branch GCC cannot if-convert: the contact is evaluated for every sphere and
// kept by a select where the sphere touches the plate.

#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/contact/plain_vec2.h"
#include "hotbed/sim/plate_walls.h"

#ifndef HOTBED_ISA_NAMESPACE
#error "HOTBED_ISA_NAMESPACE names the instruction set this file is compiled for"
#endif

namespace hotbed::sim::HOTBED_ISA_NAMESPACE {
namespace {

using contact::PlainVec2;

// As contact::plane_contact<Law, 1>: the normal is outward e_y, the tangential axes z and x.
template <typename Law>
void plate_pass(const contact::PairCoefficients& c, const contact::Wall& wall,
                const PlateSpheres& s, double dt) {
  const double outward = wall.outward;
  const double plane = wall.position;
  const SphereColumns& cols = s.c;
  const double* damping = s.damping;
  // The history's normal component (y) stays zero; the tangential ones are z and x.
  double *shear_n = s.shear_y, *shear_1 = s.shear_z, *shear_2 = s.shear_x;
  std::uint8_t* touching = s.touching;
  const int begin = s.begin, end = s.end;  // locals: the byte stores may alias s
  // The components of the plate's axes: the normal y, the tangential z and x.
  const double* y = cols.y;
  const double *v_n_of = cols.vy, *v_1 = cols.vz, *v_2 = cols.vx;
  const double *w_1 = cols.wz, *w_2 = cols.wx;
  double *f_n_of = cols.fy, *f_1_of = cols.fz, *f_2_of = cols.fx;
  double *t_1_of = cols.tz, *t_2_of = cols.tx;
  // Sphere i reads and writes only its own entries: no dependence between iterations (GCC
  // honours restrict on parameters only, hence ivdep).
#pragma GCC ivdep
  for (int i = begin; i < end; ++i) {
    const double r = cols.radius[i];
    const double overlap = r - outward * (plane - y[i]);  // contact::wall_overlap
    const bool touch = overlap > 0.0;
    const double v_n = outward * v_n_of[i];
    const contact::NormalSpring spring = Law::Normal::spring(c, overlap, r);
    const double eta_n = Law::Damping::normal(c, spring, damping[i]);
    // v_t = v + r ω × n in the plane: (v_z + r outward ω_x, v_x − r outward ω_z).
    const PlainVec2 v_t{v_1[i] + r * outward * w_2[i], v_2[i] - r * outward * w_1[i]};
    PlainVec2 stored{shear_1[i], shear_2[i]};
    const double s_t = Law::Tangential::stiffness(c, overlap, r);
    const double eta_t = Law::Damping::tangential(c, eta_n, s_t, damping[i]);
    const PlainVec2 f_t =
        Law::Tangential::force(s_t, eta_t, c.friction * spring.force, v_t, dt, stored);
    // A sphere off the plate keeps its forces and loses its history (already zero unless the
    // contact just opened).
    shear_n[i] = 0.0;
    shear_1[i] = touch ? stored.x : 0.0;
    shear_2[i] = touch ? stored.y : 0.0;
    const double f_n = f_n_of[i] - (spring.force + eta_n * v_n) * outward;
    const double f_1 = f_1_of[i] + f_t.x;
    const double f_2 = f_2_of[i] + f_t.y;
    // (r n) × f_t with n = outward e_y.
    const double t_1 = t_1_of[i] - r * outward * f_t.y;
    const double t_2 = t_2_of[i] + r * outward * f_t.x;
    f_n_of[i] = touch ? f_n : f_n_of[i];
    f_1_of[i] = touch ? f_1 : f_1_of[i];
    f_2_of[i] = touch ? f_2 : f_2_of[i];
    t_1_of[i] = touch ? t_1 : t_1_of[i];
    t_2_of[i] = touch ? t_2 : t_2_of[i];
  }
  // The flags in their own loop: a byte store in the loop above would make GCC fill 64 lanes
  // of doubles at a time, and spill them.
  for (int i = begin; i < end; ++i)
    touching[i] = cols.radius[i] - outward * (plane - y[i]) > 0.0 ? 1 : 0;
}

}  // namespace

void add_plate_contacts(const contact::LawChoice& law, const contact::PairCoefficients& c,
                        const contact::Wall& wall, const PlateSpheres& s, double dt) {
  contact::with_law(law, [&](auto chosen) { plate_pass<decltype(chosen)>(c, wall, s, dt); });
}

}  // namespace hotbed::sim::HOTBED_ISA_NAMESPACE
