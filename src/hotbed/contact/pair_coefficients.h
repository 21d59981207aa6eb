#pragma once
// Coefficients of the contact law for one pair of materials, or for a material against the
// walls, derived once per run from the case (contact_law_builder.h) and read by the kernels.
// One flat struct serves every sub-model: each reads the fields it needs, so the table is one
// contiguous array the pair loop indexes by the two spheres' materials.
//
// Linear spring-dashpot (PHYSICS.md §2):   kn [N/m], kt [N/m], η_n = damping_per_sqrt_mass √m*,
//                                          η_t = tangential_damping_ratio · η_n
// Hertz–Mindlin (PHYSICS.md §2a):          E* [Pa], G* [Pa]
// Tsuji damping from restitution:          η = tsuji_damping · √(S m*), S the contact stiffness
// Both:                                    friction μ [-], restitution e [-]

#include <cstddef>
#include <vector>

namespace hotbed::contact {

struct PairCoefficients {
  double kn = 0.0;                        ///< linear normal stiffness [N/m]
  double kt = 0.0;                        ///< linear tangential stiffness [N/m]
  double damping_per_sqrt_mass = 0.0;     ///< [√(N/m)]: η_n = this · √m* [kg/s] (linear)
  double tangential_damping_ratio = 0.0;  ///< η_t / η_n (linear damping)
  double e_star = 0.0;                    ///< effective Young's modulus E* [Pa]
  double g_star = 0.0;                    ///< effective shear modulus G* [Pa]
  double tsuji_damping = 0.0;             ///< 2 √(5/6) |β|, β = ln e / √(ln² e + π²) [-]
  double friction = 0.0;                  ///< sliding friction μ [-]
  double restitution = 1.0;               ///< e [-], for the time-step limits
};

/// The coefficients of every material pair and of every material against the walls.
class CoefficientTable {
 public:
  CoefficientTable() = default;
  explicit CoefficientTable(int materials)
      : materials_(materials),
        pairs_(static_cast<std::size_t>(materials) * static_cast<std::size_t>(materials)),
        walls_(static_cast<std::size_t>(materials)) {}

  int materials() const { return materials_; }
  const PairCoefficients& pair(int a, int b) const { return pairs_[index(a, b)]; }
  const PairCoefficients& wall(int a) const { return walls_[static_cast<std::size_t>(a)]; }
  /// Sets the pair (a, b) and its mirror (b, a).
  void set_pair(int a, int b, const PairCoefficients& c) {
    pairs_[index(a, b)] = c;
    pairs_[index(b, a)] = c;
  }
  void set_wall(int a, const PairCoefficients& c) { walls_[static_cast<std::size_t>(a)] = c; }

 private:
  std::size_t index(int a, int b) const {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(materials_) +
           static_cast<std::size_t>(b);
  }
  int materials_ = 0;
  std::vector<PairCoefficients> pairs_;
  std::vector<PairCoefficients> walls_;
};

}  // namespace hotbed::contact
