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
void plate_pass(const contact::PairCoefficients& c, const contact::Wall& wall, int slot,
                const PlateSpheres& s, double dt) {
  constexpr int kAxis = 1, a1 = 2, a2 = 0;
  const double outward = wall.outward;
  const double plane = wall.position;
  const double* __restrict x = s.position;
  const double* __restrict v = s.velocity;
  const double* __restrict w = s.angular_velocity;
  const double* __restrict radius = s.radius;
  const double* __restrict damping = s.damping;
  double* __restrict force = s.force;
  double* __restrict torque = s.torque;
  double* __restrict shear = s.wall_shear;
  std::uint8_t* __restrict touching = s.wall_touching;
  const int begin = s.begin, end = s.end;  // locals: the byte stores may alias s
  // Sphere i reads and writes only its own entries: no dependence between iterations (GCC
  // honours restrict on parameters only, hence ivdep).
#pragma GCC ivdep
  for (int i = begin; i < end; ++i) {
    const int v3 = 3 * i;
    const int h3 = 3 * (contact::kWallSlots * i + slot);
    const double r = radius[i];
    const double overlap = r - outward * (plane - x[v3 + kAxis]);  // contact::wall_overlap
    const bool touch = overlap > 0.0;
    const double v_n = outward * v[v3 + kAxis];
    const contact::NormalSpring spring = Law::Normal::spring(c, overlap, r);
    const double eta_n = Law::Damping::normal(c, spring, damping[i]);
    const PlainVec2 v_t{v[v3 + a1] + r * outward * w[v3 + a2],
                        v[v3 + a2] - r * outward * w[v3 + a1]};
    PlainVec2 stored{shear[h3 + a1], shear[h3 + a2]};
    const double s_t = Law::Tangential::stiffness(c, overlap, r);
    const double eta_t = Law::Damping::tangential(c, eta_n, s_t, damping[i]);
    const PlainVec2 f_t =
        Law::Tangential::force(s_t, eta_t, c.friction * spring.force, v_t, dt, stored);
    // A sphere off the plate keeps its forces and loses its history (already zero unless the
    // contact just opened).
    shear[h3 + kAxis] = 0.0;
    shear[h3 + a1] = touch ? stored.x : 0.0;
    shear[h3 + a2] = touch ? stored.y : 0.0;
    touching[contact::kWallSlots * i + slot] = touch ? 1 : 0;
    const double f_n = force[v3 + kAxis] - (spring.force + eta_n * v_n) * outward;
    const double f_1 = force[v3 + a1] + f_t.x;
    const double f_2 = force[v3 + a2] + f_t.y;
    const double t_1 = torque[v3 + a1] - r * outward * f_t.y;
    const double t_2 = torque[v3 + a2] + r * outward * f_t.x;
    force[v3 + kAxis] = touch ? f_n : force[v3 + kAxis];
    force[v3 + a1] = touch ? f_1 : force[v3 + a1];
    force[v3 + a2] = touch ? f_2 : force[v3 + a2];
    torque[v3 + a1] = touch ? t_1 : torque[v3 + a1];
    torque[v3 + a2] = touch ? t_2 : torque[v3 + a2];
  }
}

}  // namespace

void add_plate_contacts(const contact::LawChoice& law, const contact::PairCoefficients& c,
                        const contact::Wall& wall, int slot, const PlateSpheres& s, double dt) {
  contact::with_law(law, [&](auto chosen) { plate_pass<decltype(chosen)>(c, wall, slot, s, dt); });
}

}  // namespace hotbed::sim::HOTBED_ISA_NAMESPACE
