#pragma once
// What a picture of the bed needs from a snapshot, seen from the front in the x–z plane
// (docs/paper.md Fig. 1; a bed more than one sphere thick shows every sphere projected onto
// that plane): each sphere's centre, radius and temperature, and how many
// spheres its body holds (1 for a free sphere), so agglomerates can be told apart by size.
// Lighter than the snapshot itself (single precision, no velocities, no gas) because it travels
// to a browser while the run goes on.

#include <cstdint>
#include <vector>

namespace hotbed::particles {
class ParticleStore;
}

namespace hotbed::sim {

struct BedPicture {
  double time = 0.0;                    ///< simulated time of the snapshot [s]
  double width = 0.0;                   ///< the bed's x extent [m]
  double height = 0.0;                  ///< its z extent [m]
  std::vector<float> x, z, radius;      ///< [m]
  std::vector<float> temperature;       ///< [K]
  std::vector<std::int32_t> body_size;  ///< spheres in the sphere's body; 1: free
};

/// The picture of the spheres `p` at `time` in a bed `width` × `height` [m].
BedPicture bed_picture(const particles::ParticleStore& p, double time, double width, double height);

}  // namespace hotbed::sim
