#pragma once
// The bed has no lid (PHYSICS.md §2): its top, z = outlet [m], is where the gas grid ends and
// the gas leaves. A sphere or body centre above it has left the bed: it feels no gas, deposits
// no volume (coupling/voidage_deposition.h) and is taken out of the run (sim/elutriation.h).

namespace hotbed {

/// True when a sphere or body centre at height z [m] is above the outlet at `outlet` [m].
inline bool above_outlet(double z, double outlet) { return z > outlet; }

}  // namespace hotbed
