#pragma once
// The gas-phase solver (PHYSICS.md §3): volume-averaged incompressible flow, "model B", on the
// staggered GasGrid, constant ρ and μ (gas_properties.h).
//
//   ε ρ (∂u/∂t + u·∇u) = −∇p − K (u − V̄) + ∇·(ε μ ∇u) + ε ρ g        momentum [N/m³]
//   (u = (u, v, w) on the x-, y- and z-faces)
//   ∂ε/∂t + ∇·(ε u) = 0                                                continuity [1/s]
//
// u [m/s] is the interstitial velocity, p [Pa] the absolute pressure, ε the voidage clamped below
// at ε_floor (the clamp applies in this solver only), K [kg/(m³ s)] and K V̄ the particles' drag
// per cell from MomentumExchange, g [m/s²]. Expanding the conservative model-B
// form ∂(ερu)/∂t + ∇·(ερuu) = ερ(∂u/∂t + u·∇u) + ρu(∂ε/∂t + ∇·(εu)), the last bracket vanishes
// by continuity, so this non-conservative form is the model-B equation of PHYSICS.md §3. The
// viscous stress is modelled as ε μ ∇u (the ∇uᵀ part and bulk viscosity are dropped).
//
// One step of Δt (first order in time, incremental pressure projection):
//   1. faces: ε_f, K_f, (K V̄)_f = the mean of the two neighbouring cells (one cell at the
//      walls, inlet and outlet faces), ε taken from the clamped cell values.
//   2. predictor, advection (hybrid: central where the cell Péclet number |u| h/ν ≤ 2, else
//      first-order upwind) and viscous terms (central, second order) explicit, old pressure
//      gradient explicit, drag implicit pointwise:
//        u* = (ε_f ρ uⁿ/Δt − ε_f ρ uⁿ·∇uⁿ + ∇·(ε μ ∇uⁿ) − ∇pⁿ + ε_f ρ g + (K V̄)_f)
//             / (ε_f ρ/Δt + K_f)
//      for u, v and w alike; ε in a viscous flux across a cell edge is the mean of the (up to
//      four) cells around that edge.
//   3. correction u = u* − a_f ∇φ, a_f = Δt/(ε_f ρ + K_f Δt), p ← p + φ, with φ from
//        Σ_f ε_f a_f A_f ∂φ/∂n = Σ_f ε_f u*·n A_f + (εⁿ⁺¹ − εⁿ) V_c/Δt     in every cell,
//      so that Σ_f ε_f u·n A_f + (εⁿ⁺¹ − εⁿ) V_c/Δt = 0 holds per cell to the solve's accuracy.
//      The matrix is SPD (5- or 7-point, Dirichlet at the outlet). One cell thick, it is
//      factorised by sparse LDLᵀ (Eigen SimplicialLDLT, cells numbered along the shorter grid
//      direction, pattern analysed once, refactorised only when the coefficients change):
//      round-off continuity. With ny > 1 the fill-in of a factorisation grows too fast (23 s
//      per step at 123k cells, docs/performance.md), so conjugate gradients with the diagonal
//      preconditioner solve it from φ = 0 to a relative residual of kPressureTolerance (0.46 s
//      at 123k cells; hypre's BoomerAMG is 1.3× faster but needs MPI in the process).
// Boundaries:
//   side walls (x-faces i = 0, nx)   u = 0; v, w ghost −v, −w (no-slip) or +v, +w (free-slip)
//   front and back (y-faces j = 0, ny, ny > 1)  v = 0; u, w ghost by gas.front_back_walls
//   inlet (z-face k = 0)             w = U/ε_f (superficial velocity U exactly; a jet's U on
//                                    its orifice, set_inlet_profile), u = v = 0 at z = 0
//   outlet (z-face k = nz)           p = p_out at the face (φ = 0, half a cell above the top
//                                    centres); ∂/∂z = 0 for advection and diffusion of u, v, w
// With one cell through the thickness (ny = 1) the front and back plates exert no friction on
// the gas: a modelling choice of the bed one sphere thick (their Hele-Shaw friction 12 μ u/t²
// [N/m³] for a gap t is left out), and v = 0.
//
// Stability: explicit advection and diffusion limit Δt (gas_step_limits.h); the implicit drag
// does not. Validity: low-Mach, isothermal properties, laminar (no turbulence model).

#include <memory>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"
#include "hotbed/gas/gas_pressure_drop.h"
#include "hotbed/gas/gas_properties.h"
#include "hotbed/gas/gas_step_limits.h"
#include "hotbed/params/case_params.h"

namespace hotbed::gas {

/// Relative residual ‖b − A φ‖/‖b‖ to which conjugate gradients solve the pressure equation of
/// a grid more than one cell thick [-].
inline constexpr double kPressureTolerance = 1e-10;

/// Boundary conditions and limits of the gas solver (SI).
struct GasSolverSettings {
  double inlet_superficial_velocity = 0.75;  ///< U [m/s] through the distributor
  double outlet_pressure = 101325.0;         ///< p_out [Pa] at the top face
  Vec3 gravity{0.0, 0.0, -9.81};             ///< g [m/s²]
  params::SideWallCondition side_walls = params::SideWallCondition::kNoSlip;
  /// The front and back plates when the grid is more than one cell thick.
  params::SideWallCondition front_back_walls = params::SideWallCondition::kNoSlip;
  double voidage_floor = 0.3;   ///< ε_floor [-], ε is clamped below at it in the solver
  double temperature = 368.15;  ///< gas temperature of initial_field() [K]
};

/// Advances a GasField by one gas step; see the file comment. Holds only scratch storage and the
/// factorised pressure matrix, so one solver serves any field on its grid. Move-only.
class GasSolver {
 public:
  /// The case's grid (geometry and gas.cells_*), gas_properties(gas), U, p_out, side walls,
  /// voidage floor, gravity (zero when gravity.enabled is false) and gas.initial_temperature.
  explicit GasSolver(const params::CaseParams& params);
  GasSolver(const GasGrid& grid, const GasProperties& properties,
            const GasSolverSettings& settings);
  ~GasSolver();
  GasSolver(GasSolver&&) noexcept;
  GasSolver& operator=(GasSolver&&) noexcept;

  /// Gas with ε = 1, u = v = 0, w = U on every z-face and the hydrostatic pressure of the gas,
  /// p = p_out − ρ g_z (H − z) at the cell centres.
  GasField initial_field() const;

  /// Advances `field` by `dt` [s]: u, v, w and pressure change. The caller sets field.voidage (ε of
  /// the new time) and field.voidage_old (ε of the previous step); `exchange` holds K and K V̄
  /// per cell (empty vectors: no particles). Errors (grid or sizes that do not match, dt not
  /// positive, a pressure matrix that cannot be factorised or solved) leave `field` unchanged. All
  /// scratch and the factorisation's storage are sized at construction: no heap allocation per step
  /// (Eigen's factorize() builds one unused temporary that GCC elides at -O2).
  Status step(GasField& field, const MomentumExchange& exchange, double dt);

  /// ΔP [Pa] net of the gas head, with this solver's gravity and outlet pressure.
  double pressure_drop(const GasField& field) const;

  const GasGrid& grid() const { return grid_; }
  const GasProperties& properties() const { return properties_; }
  const GasSolverSettings& settings() const { return settings_; }
  /// U [m/s] through the distributor from the next step on (a ramped inlet, gas/inlet_ramp.h);
  /// the pressure matrix does not depend on it.
  void set_inlet_velocity(double u) { settings_.inlet_superficial_velocity = u; }
  /// The distributor's superficial velocity face by face (nx ny values, gas/inlet_jet.h) from
  /// the next step on, in place of the uniform U; empty: uniform again.
  void set_inlet_profile(std::vector<double> u) { inlet_profile_ = std::move(u); }

 private:
  struct PressureSystem;

  void face_coefficients(const GasField& field, const MomentumExchange& exchange);
  void edge_voidages();
  void predict_u(const GasField& field, double dt);
  void predict_v(const GasField& field, double dt);
  void predict_w(const GasField& field, double dt);
  bool assemble_and_factorize();
  bool solve_pressure();
  void pressure_rhs(double dt);
  void correct(GasField& field) const;

  GasGrid grid_;
  GasProperties properties_;
  GasSolverSettings settings_;
  std::vector<double> inlet_profile_;  // per distributor face [m/s]; empty: uniform U

  // Scratch, sized once: clamped cell ε (new, old); face ε, K and K V̄; ε on the cell edges
  // along y (x–z edges), along z (x–y edges) and along x (y–z edges; these two for ny > 1).
  std::vector<double> eps_, eps_old_;
  std::vector<double> eps_u_, k_u_, kv_u_, eps_v_, k_v_, kv_v_, eps_w_, k_w_, kv_w_;
  std::vector<double> eps_xz_, eps_xy_, eps_yz_;
  // ε on one edge: along y at (i dx, k dz) in layer j, along z at (i dx, j dy) in layer k, along
  // x at (j dy, k dz) in column i.
  double& edge_xz(int i, int j, int k) {
    return eps_xz_[static_cast<std::size_t>(i + (grid_.nx + 1) * (j + grid_.ny * k))];
  }
  double& edge_xy(int i, int j, int k) {
    return eps_xy_[static_cast<std::size_t>(i + (grid_.nx + 1) * (j + (grid_.ny + 1) * k))];
  }
  double& edge_yz(int i, int j, int k) {
    return eps_yz_[static_cast<std::size_t>(i + grid_.nx * (j + (grid_.ny + 1) * k))];
  }
  std::vector<double> u_star_, v_star_, w_star_;
  std::vector<double> a_u_, a_v_, a_w_;  // a_f = Δt/(ε_f ρ + K_f Δt) [m³ s/kg]
  std::unique_ptr<PressureSystem> system_;
};

}  // namespace hotbed::gas
