#pragma once
// The largest overlap of a contact between the steps (PHYSICS.md §5: f_rep,max = kn δmax).
// The loop samples the overlap at the steps, so the peak of a collision falls between two of
// them and max δ_n underestimates it by up to 1 − cos(ω Δt/2) — 1.3 % for the 0.8 mm spheres
// at Δt = 4e-6 s (ω ≈ 8e4 s⁻¹), at random with the collision's phase. A parabola through the
// last three samples δ_a, δ_b, δ_c (equal steps), when the middle one is the largest, has its
// vertex at
//
//   δ_peak = δ_b + (δ_a − δ_c)² / (8 (2 δ_b − δ_a − δ_c))
//
// within half a step of b, and is exact to third order in Δt for a smooth δ(t). Units: [m].

namespace hotbed::bridges {

/// The interpolated peak of the samples a, b, c [m] (oldest first) when b ≥ a and b > c, else b.
inline double interpolated_peak(double a, double b, double c) {
  if (!(b >= a && b > c)) return b;
  return b + (a - c) * (a - c) / (8.0 * (2.0 * b - a - c));
}

}  // namespace hotbed::bridges
