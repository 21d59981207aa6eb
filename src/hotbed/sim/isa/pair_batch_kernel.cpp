// The batch kernel of sim/pair_batch.h, compiled once per instruction set: CMake builds this
// file with -march=x86-64 (baseline), x86-64-v3 (AVX2) and x86-64-v4 (AVX-512), each in its
// own namespace HOTBED_ISA_NAMESPACE, with -fno-math-errno and -fno-trapping-math so that the
// square roots and the branches of the law can be if-converted into SIMD lanes (neither flag
// changes a result: no errno is read and no FP trap is enabled; -ffp-contract=off still holds).

#include <cmath>

#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/contact/plain_vec3.h"
#include "hotbed/sim/pair_batch.h"

#ifndef HOTBED_ISA_NAMESPACE
#error "HOTBED_ISA_NAMESPACE names the instruction set this file is compiled for"
#endif

namespace hotbed::sim::HOTBED_ISA_NAMESPACE {
namespace {

using contact::PlainVec3;

template <typename Law>
void evaluate(const contact::PairCoefficients& c, PairBatch& b, int n, double dt) {
  // Restrict-qualified columns: nothing aliases, so the loop vectorises.
  const double* __restrict dx = b.dx;
  const double* __restrict dy = b.dy;
  const double* __restrict dz = b.dz;
  const double* __restrict sum_r = b.sum_r;
  const double* __restrict r_i = b.r_i;
  const double* __restrict r_j = b.r_j;
  const double* __restrict v_ix = b.v_ix;
  const double* __restrict v_iy = b.v_iy;
  const double* __restrict v_iz = b.v_iz;
  const double* __restrict v_jx = b.v_jx;
  const double* __restrict v_jy = b.v_jy;
  const double* __restrict v_jz = b.v_jz;
  const double* __restrict w_ix = b.w_ix;
  const double* __restrict w_iy = b.w_iy;
  const double* __restrict w_iz = b.w_iz;
  const double* __restrict w_jx = b.w_jx;
  const double* __restrict w_jy = b.w_jy;
  const double* __restrict w_jz = b.w_jz;
  const double* __restrict damping = b.damping;
  double* __restrict sx = b.sx;
  double* __restrict sy = b.sy;
  double* __restrict sz = b.sz;
  double* __restrict nx = b.nx;
  double* __restrict ny = b.ny;
  double* __restrict nz = b.nz;
  double* __restrict overlap_out = b.overlap;
  double* __restrict r_eff_out = b.r_eff;
  double* __restrict fx = b.fx;
  double* __restrict fy = b.fy;
  double* __restrict fz = b.fz;
  double* __restrict t_ix = b.t_ix;
  double* __restrict t_iy = b.t_iy;
  double* __restrict t_iz = b.t_iz;
  double* __restrict t_jx = b.t_jx;
  double* __restrict t_jy = b.t_jy;
  double* __restrict t_jz = b.t_jz;
  for (int k = 0; k < n; ++k) {
    // As the scalar pair loop: distance, unit normal and overlap from d = x_j − x_i.
    const PlainVec3 d{dx[k], dy[k], dz[k]};
    const double dist2 = d.squaredNorm();
    const double inv_dist = 1.0 / std::sqrt(dist2);
    const double dist = dist2 * inv_dist;
    const PlainVec3 normal = d * inv_dist;
    const double overlap = sum_r[k] - dist;
    const double r_eff = contact::reduced_radius(r_i[k], r_j[k]);
    PlainVec3 shear{sx[k], sy[k], sz[k]};
    const contact::BasicContactForce<PlainVec3> f = contact::pair_contact<Law, PlainVec3>(
        c, normal, overlap, r_i[k], r_j[k], PlainVec3{v_ix[k], v_iy[k], v_iz[k]},
        PlainVec3{v_jx[k], v_jy[k], v_jz[k]}, PlainVec3{w_ix[k], w_iy[k], w_iz[k]},
        PlainVec3{w_jx[k], w_jy[k], w_jz[k]}, damping[k], r_eff, dt, shear);
    sx[k] = shear.x;
    sy[k] = shear.y;
    sz[k] = shear.z;
    nx[k] = normal.x;
    ny[k] = normal.y;
    nz[k] = normal.z;
    overlap_out[k] = overlap;
    r_eff_out[k] = r_eff;
    fx[k] = f.force_on_i.x;
    fy[k] = f.force_on_i.y;
    fz[k] = f.force_on_i.z;
    t_ix[k] = f.torque_on_i.x;
    t_iy[k] = f.torque_on_i.y;
    t_iz[k] = f.torque_on_i.z;
    t_jx[k] = f.torque_on_j.x;
    t_jy[k] = f.torque_on_j.y;
    t_jz[k] = f.torque_on_j.z;
  }
}

}  // namespace

void evaluate_pair_batch(const contact::LawChoice& law, const contact::PairCoefficients& c,
                         PairBatch& batch, int n, double dt) {
  contact::with_law(law, [&](auto chosen) { evaluate<decltype(chosen)>(c, batch, n, dt); });
}

}  // namespace hotbed::sim::HOTBED_ISA_NAMESPACE
