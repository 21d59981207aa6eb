#pragma once
// Sphere–sphere contacts evaluated in batches: the pair loop walks its range of the half list
// entry by entry through the list's index columns (owner i, partner j) without a branch on
// whether a pair touches, keeping up to kCapacity touching contacts as (i, j, entry k) with
// d = x_j − x_i; it then loads their radii, velocities, damping constants and histories from the
// store's columns into the batch's (one array per component), one call of the batch kernel
// evaluates the contact law on all of them, and the loop adds the forces in list order, calling
// the contact hooks (contact_hooks.h) on the way. The kernel is one loop over the
// columns with no branch GCC cannot if-convert, so it runs in SIMD lanes: 8 contacts at a time
// with AVX-512, 4 with AVX2, 2 with SSE2. Every lane computes the same IEEE operations in the
// same order as the scalar kernel (contact_law.h with PlainVec3), and the forces are summed in
// the same order as before, so results do not depend on the batch or on the instruction set.
//
// The kernel is compiled once per instruction set (sim/isa/pair_batch_kernel.cpp) and chosen
// at run time from what the CPU has, or forced by the CMake option HOTBED_ISA (isa.h).

#include <cstdint>

#include "hotbed/contact/law_registry.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/sim/isa.h"

namespace hotbed::sim {

struct PairBatch {
  static constexpr int kCapacity = 64;
  // The contact's spheres i < j and list entry k (the loop's, the kernel does not read them).
  alignas(64) std::int32_t i[kCapacity], j[kCapacity];
  alignas(64) std::int64_t k[kCapacity];
  // Inputs, per contact: d = x_j − x_i [m], r_i + r_j, r_i, r_j [m], velocities [m/s],
  // angular velocities [rad/s], the damping constant of the entry.
  alignas(64) double dx[kCapacity], dy[kCapacity], dz[kCapacity];
  alignas(64) double sum_r[kCapacity], r_i[kCapacity], r_j[kCapacity];
  alignas(64) double v_ix[kCapacity], v_iy[kCapacity], v_iz[kCapacity];
  alignas(64) double v_jx[kCapacity], v_jy[kCapacity], v_jz[kCapacity];
  alignas(64) double w_ix[kCapacity], w_iy[kCapacity], w_iz[kCapacity];
  alignas(64) double w_jx[kCapacity], w_jy[kCapacity], w_jz[kCapacity];
  alignas(64) double damping[kCapacity];
  // In and out: the tangential history of the entry.
  alignas(64) double sx[kCapacity], sy[kCapacity], sz[kCapacity];
  // Outputs: unit normal i → j, overlap [m], R* [m], force on i [N], torques on i and j [N m].
  alignas(64) double nx[kCapacity], ny[kCapacity], nz[kCapacity];
  alignas(64) double overlap[kCapacity], r_eff[kCapacity];
  alignas(64) double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  alignas(64) double t_ix[kCapacity], t_iy[kCapacity], t_iz[kCapacity];
  alignas(64) double t_jx[kCapacity], t_jy[kCapacity], t_jz[kCapacity];
};

/// Evaluates contacts [0, n) of `batch` under the law with the coefficients `c` (one material
/// pair for the whole batch) and DEM step dt [s].
using PairBatchKernel = void (*)(const contact::LawChoice& law, const contact::PairCoefficients& c,
                                 PairBatch& batch, int n, double dt);

/// The kernel compiled for `isa` (the baseline one where `isa` was not built).
PairBatchKernel pair_batch_kernel(Isa isa);

}  // namespace hotbed::sim
