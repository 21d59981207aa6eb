// The sphere passes of sim/sphere_passes.h, compiled once per instruction set like the pair
// batch kernel (pair_batch_kernel.cpp: the same flags, its own namespace
// HOTBED_ISA_NAMESPACE). Each loop body is branch-free (selects where the sphere is free) and
// sphere i touches only its own entries, so the loops vectorise.

#include "hotbed/sim/sphere_passes.h"

#ifndef HOTBED_ISA_NAMESPACE
#error "HOTBED_ISA_NAMESPACE names the instruction set this file is compiled for"
#endif

namespace hotbed::sim::HOTBED_ISA_NAMESPACE {

bool first_half(const SphereColumns& c, const DriftCheck& check, int begin, int end, double dt) {
  const double half = 0.5 * dt;
  const double limit2 = check.limit2, outlet = check.outlet;
  int moved = 0;
#pragma GCC ivdep
  for (int i = begin; i < end; ++i) {
    const bool free = c.body[i] < 0;
    const double a = half / c.mass[i];
    const double vx = c.vx[i] + a * c.fx[i];
    const double vy = c.vy[i] + a * c.fy[i];
    const double vz = c.vz[i] + a * c.fz[i];
    const double x = free ? c.x[i] + dt * vx : c.x[i];
    const double y = free ? c.y[i] + dt * vy : c.y[i];
    const double z = free ? c.z[i] + dt * vz : c.z[i];
    const double b = half / c.inertia[i];
    const double wx = c.wx[i] + b * c.tx[i];
    const double wy = c.wy[i] + b * c.ty[i];
    const double wz = c.wz[i] + b * c.tz[i];
    c.vx[i] = free ? vx : c.vx[i];
    c.vy[i] = free ? vy : c.vy[i];
    c.vz[i] = free ? vz : c.vz[i];
    c.wx[i] = free ? wx : c.wx[i];
    c.wy[i] = free ? wy : c.wy[i];
    c.wz[i] = free ? wz : c.wz[i];
    c.x[i] = x;
    c.y[i] = y;
    c.z[i] = z;
    const double dx = x - check.x[i], dy = y - check.y[i], dz = z - check.z[i];
    // A free sphere above the outlet leaves at the rebuild (core/open_top.h).
    moved |= (free && z > outlet) || dx * dx + dy * dy + dz * dz > limit2;
  }
  return moved != 0;
}

namespace {

// The second half kick of sphere i with force (fx, fy, fz) where `kicked`: every operand is
// loaded unconditionally, so the selects need no masked loads and the loops vectorise.
[[gnu::always_inline]] inline void half_kick(const SphereColumns& c, int i, double half,
                                             bool kicked, double fx, double fy, double fz) {
  const double a = half / c.mass[i];
  const double b = half / c.inertia[i];
  const double vx = c.vx[i], vy = c.vy[i], vz = c.vz[i];
  const double wx = c.wx[i], wy = c.wy[i], wz = c.wz[i];
  const double tx = c.tx[i], ty = c.ty[i], tz = c.tz[i];
  c.vx[i] = kicked ? vx + a * fx : vx;
  c.vy[i] = kicked ? vy + a * fy : vy;
  c.vz[i] = kicked ? vz + a * fz : vz;
  c.wx[i] = kicked ? wx + b * tx : wx;
  c.wy[i] = kicked ? wy + b * ty : wy;
  c.wz[i] = kicked ? wz + b * tz : wz;
}

}  // namespace

void gravity_and_kick(const SphereColumns& c, const double* g, bool kick, int begin, int end,
                      double dt) {
  const double half = 0.5 * dt;
  const double gx = g[0], gy = g[1], gz = g[2];
#pragma GCC ivdep
  for (int i = begin; i < end; ++i) {
    const double m = c.mass[i];
    const double fx = c.fx[i] + m * gx;
    const double fy = c.fy[i] + m * gy;
    const double fz = c.fz[i] + m * gz;
    c.fx[i] = fx;
    c.fy[i] = fy;
    c.fz[i] = fz;
    half_kick(c, i, half, kick & (c.body[i] < 0), fx, fy, fz);
  }
}

void kick(const SphereColumns& c, int begin, int end, double dt) {
  const double half = 0.5 * dt;
#pragma GCC ivdep
  for (int i = begin; i < end; ++i) half_kick(c, i, half, c.body[i] < 0, c.fx[i], c.fy[i], c.fz[i]);
}

}  // namespace hotbed::sim::HOTBED_ISA_NAMESPACE
