#include "hotbed/gas/gas_solver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "hotbed/params/field_checks.h"

namespace hotbed::gas {
namespace {

// a ∂φ/∂s at node P with neighbours m (upstream for a > 0) and p, spacing h [m]: central where
// the cell Péclet number |a| h/ν ≤ 2, first-order upwind above (Spalding's hybrid scheme).
inline double advection(double a, double phi_m, double phi_c, double phi_p, double h, double nu) {
  if (std::abs(a) * h <= 2.0 * nu) return a * (phi_p - phi_m) / (2.0 * h);
  return a > 0.0 ? a * (phi_c - phi_m) / h : a * (phi_p - phi_c) / h;
}

// The ghost value's sign for a velocity along a wall: −1 for no-slip (zero at the wall), +1 for
// free-slip (zero gradient across it).
double ghost_sign(params::SideWallCondition c) {
  return c == params::SideWallCondition::kFreeSlip ? 1.0 : -1.0;
}

GasSolverSettings case_settings(const params::CaseParams& p) {
  GasSolverSettings s;
  s.inlet_superficial_velocity = p.gas.inlet_superficial_velocity;
  s.outlet_pressure = p.gas.outlet_pressure;
  s.gravity = p.gravity.enabled ? p.gravity.acceleration : Vec3::Zero();
  s.side_walls = p.gas.side_walls;
  s.voidage_floor = p.gas.voidage_floor;
  s.temperature = p.gas.initial_temperature;
  return s;
}

}  // namespace

// The pressure-correction matrix A φ = b: A_cc = Σ_f T_f, A_cn = −T_f over the cell's open
// faces, T_f = ε_f a_f A_f / h_f (h_f = dz/2 at the outlet, Dirichlet φ = 0). Only the upper
// triangle is stored. One cell thick, cells are numbered along the shorter grid direction,
// which keeps the bandwidth at min(nx, nz) and lets the natural ordering factorise without a
// copy; more than one cell thick, cells keep their grid order and conjugate gradients solve.
struct GasSolver::PressureSystem {
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  Matrix matrix;
  Eigen::SimplicialLDLT<Matrix, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt;
  Eigen::ConjugateGradient<Matrix, Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
  bool iterative = false;
  std::vector<int> row;    // cell → unknown
  std::vector<int> diag;   // unknown → position of A_cc in the value array
  std::vector<int> x_off;  // x-face → position of its off-diagonal (−1: wall)
  std::vector<int> y_off;  // y-face → position of its off-diagonal (−1: plate)
  std::vector<int> z_off;  // z-face → position of its off-diagonal (−1: inlet, outlet)
  std::vector<double> coef_x, coef_y, coef_z;              // T_f of the factorised matrix
  std::vector<double> coef_x_new, coef_y_new, coef_z_new;  // T_f of this step
  Eigen::VectorXd rhs, phi;
  bool factorized = false;

  explicit PressureSystem(const GasGrid& g)
      : iterative(g.three_d()),
        row(g.cells()),
        diag(g.cells()),
        x_off(g.x_faces(), -1),
        y_off(g.y_faces(), -1),
        z_off(g.z_faces(), -1),
        coef_x(g.x_faces(), 0.0),
        coef_y(g.y_faces(), 0.0),
        coef_z(g.z_faces(), 0.0),
        coef_x_new(g.x_faces(), 0.0),
        coef_y_new(g.y_faces(), 0.0),
        coef_z_new(g.z_faces(), 0.0),
        rhs(static_cast<Eigen::Index>(g.cells())),
        phi(static_cast<Eigen::Index>(g.cells())) {
    const bool x_fastest = iterative || g.nx <= g.nz;
    for (int k = 0; k < g.nz; ++k) {
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) {
          const auto c = static_cast<int>(g.cell(i, j, k));
          row[g.cell(i, j, k)] = x_fastest ? c : k + g.nz * i;
        }
      }
    }
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(4 * g.cells());
    auto upper = [&](std::size_t a, std::size_t b) {
      entries.emplace_back(std::min(row[a], row[b]), std::max(row[a], row[b]), 1.0);
    };
    for (std::size_t c = 0; c < g.cells(); ++c) upper(c, c);
    for_each_interior_face(g, upper);
    const auto n = static_cast<int>(g.cells());
    matrix.resize(n, n);
    matrix.setFromTriplets(entries.begin(), entries.end());
    matrix.makeCompressed();
    auto position = [&](std::size_t a, std::size_t b) {
      const int r = std::min(row[a], row[b]), col = std::max(row[a], row[b]);
      const int* inner = matrix.innerIndexPtr();
      const int begin = matrix.outerIndexPtr()[col], end = matrix.outerIndexPtr()[col + 1];
      return static_cast<int>(std::lower_bound(inner + begin, inner + end, r) - inner);
    };
    for (std::size_t c = 0; c < g.cells(); ++c) diag[row[c]] = position(c, c);
    for (int k = 0; k < g.nz; ++k) {
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 1; i < g.nx; ++i)
          x_off[g.x_face(i, j, k)] = position(g.cell(i - 1, j, k), g.cell(i, j, k));
        if (j == 0) continue;
        for (int i = 0; i < g.nx; ++i)
          y_off[g.y_face(i, j, k)] = position(g.cell(i, j - 1, k), g.cell(i, j, k));
      }
    }
    for (int k = 1; k < g.nz; ++k) {
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i)
          z_off[g.z_face(i, j, k)] = position(g.cell(i, j, k - 1), g.cell(i, j, k));
      }
    }
    if (iterative) {
      cg.setTolerance(kPressureTolerance);
    } else {
      ldlt.analyzePattern(matrix);
    }
  }

  // pair(a, b) for the two cells of every interior face: x-faces, y-faces, then z-faces.
  template <typename Pair>
  static void for_each_interior_face(const GasGrid& g, Pair pair) {
    for (int k = 0; k < g.nz; ++k) {
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 1; i < g.nx; ++i) pair(g.cell(i - 1, j, k), g.cell(i, j, k));
      }
    }
    for (int k = 0; k < g.nz; ++k) {
      for (int j = 1; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) pair(g.cell(i, j - 1, k), g.cell(i, j, k));
      }
    }
    for (int k = 1; k < g.nz; ++k) {
      for (int j = 0; j < g.ny; ++j) {
        for (int i = 0; i < g.nx; ++i) pair(g.cell(i, j, k - 1), g.cell(i, j, k));
      }
    }
  }
};

GasSolver::GasSolver(const params::CaseParams& params)
    : GasSolver(GasGrid::of(params), gas_properties(params.gas), case_settings(params)) {}

GasSolver::GasSolver(const GasGrid& grid, const GasProperties& properties,
                     const GasSolverSettings& settings)
    : grid_(grid),
      properties_(properties),
      settings_(settings),
      eps_(grid.cells()),
      eps_old_(grid.cells()),
      eps_u_(grid.x_faces()),
      k_u_(grid.x_faces()),
      kv_u_(grid.x_faces()),
      eps_v_(grid.y_faces()),
      k_v_(grid.y_faces()),
      kv_v_(grid.y_faces()),
      eps_w_(grid.z_faces()),
      k_w_(grid.z_faces()),
      kv_w_(grid.z_faces()),
      eps_xz_(static_cast<std::size_t>(grid.nx + 1) * grid.ny * (grid.nz + 1)),
      eps_xy_(grid.three_d() ? static_cast<std::size_t>(grid.nx + 1) * (grid.ny + 1) * grid.nz : 0),
      eps_yz_(grid.three_d() ? static_cast<std::size_t>(grid.nx) * (grid.ny + 1) * (grid.nz + 1)
                             : 0),
      u_star_(grid.x_faces(), 0.0),
      v_star_(grid.y_faces(), 0.0),
      w_star_(grid.z_faces(), 0.0),
      a_u_(grid.x_faces(), 0.0),
      a_v_(grid.y_faces(), 0.0),
      a_w_(grid.z_faces(), 0.0) {
  if (grid.nx >= 1 && grid.ny >= 1 && grid.nz >= 1)
    system_ = std::make_unique<PressureSystem>(grid);
}

GasSolver::~GasSolver() = default;
GasSolver::GasSolver(GasSolver&&) noexcept = default;
GasSolver& GasSolver::operator=(GasSolver&&) noexcept = default;

GasField GasSolver::initial_field() const {
  GasField f(grid_, settings_.outlet_pressure, settings_.temperature);
  const double rho_g = properties_.density * settings_.gravity.z();
  for (int k = 0; k < grid_.nz; ++k) {
    const double p = settings_.outlet_pressure - rho_g * (grid_.height - grid_.cell_z(k));
    for (int j = 0; j < grid_.ny; ++j) {
      for (int i = 0; i < grid_.nx; ++i) f.pressure[grid_.cell(i, j, k)] = p;
    }
  }
  std::fill(f.w.begin(), f.w.end(), settings_.inlet_superficial_velocity);
  return f;
}

double GasSolver::pressure_drop(const GasField& field) const {
  return gas::pressure_drop(field, properties_, settings_.gravity.z(), settings_.outlet_pressure);
}

void GasSolver::face_coefficients(const GasField& f, const MomentumExchange& m) {
  const GasGrid& g = grid_;
  const double floor = settings_.voidage_floor;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    eps_[c] = solver_voidage(f.voidage[c], floor);
    eps_old_[c] = solver_voidage(f.voidage_old[c], floor);
  }
  const bool particles = !m.coefficient.empty();
  auto k_of = [&](std::size_t c) { return particles ? m.coefficient[c] : 0.0; };
  auto kvx_of = [&](std::size_t c) { return particles ? m.particle_momentum_x[c] : 0.0; };
  auto kvy_of = [&](std::size_t c) { return particles ? m.particle_momentum_y[c] : 0.0; };
  auto kvz_of = [&](std::size_t c) { return particles ? m.particle_momentum_z[c] : 0.0; };
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i <= g.nx; ++i) {
        const auto [a, b] = g.x_face_cells(i, j, k);
        const std::size_t fu = g.x_face(i, j, k);
        eps_u_[fu] = 0.5 * (eps_[a] + eps_[b]);
        k_u_[fu] = 0.5 * (k_of(a) + k_of(b));
        kv_u_[fu] = 0.5 * (kvx_of(a) + kvx_of(b));
      }
    }
  }
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j <= g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const auto [a, b] = g.y_face_cells(i, j, k);
        const std::size_t fv = g.y_face(i, j, k);
        eps_v_[fv] = 0.5 * (eps_[a] + eps_[b]);
        k_v_[fv] = 0.5 * (k_of(a) + k_of(b));
        kv_v_[fv] = 0.5 * (kvy_of(a) + kvy_of(b));
      }
    }
  }
  for (int k = 0; k <= g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const auto [a, b] = g.z_face_cells(i, j, k);
        const std::size_t fw = g.z_face(i, j, k);
        eps_w_[fw] = 0.5 * (eps_[a] + eps_[b]);
        k_w_[fw] = 0.5 * (k_of(a) + k_of(b));
        kv_w_[fw] = 0.5 * (kvz_of(a) + kvz_of(b));
      }
    }
  }
  edge_voidages();
}

namespace {

// The mean of ε over the cells i0…i1 × j0…j1 × k0…k1 clamped into the grid (an edge's up to
// four cells), summed k, then j, then i innermost.
double mean_voidage(const GasGrid& g, const std::vector<double>& eps, int i0, int i1, int j0,
                    int j1, int k0, int k1) {
  double sum = 0.0;
  int n = 0;
  for (int kk = std::max(k0, 0); kk <= std::min(k1, g.nz - 1); ++kk) {
    for (int jj = std::max(j0, 0); jj <= std::min(j1, g.ny - 1); ++jj) {
      for (int ii = std::max(i0, 0); ii <= std::min(i1, g.nx - 1); ++ii) {
        sum += eps[g.cell(ii, jj, kk)];
        ++n;
      }
    }
  }
  return sum / n;
}

}  // namespace

void GasSolver::edge_voidages() {
  const GasGrid& g = grid_;
  // Edges along y at (i dx, k dz) in layer j: the cells (i−1…i, j, k−1…k).
  for (int k = 0; k <= g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i <= g.nx; ++i)
        edge_xz(i, j, k) = mean_voidage(g, eps_, i - 1, i, j, j, k - 1, k);
    }
  }
  if (!g.three_d()) return;
  // Edges along z at (i dx, j dy) in layer k, and along x at (j dy, k dz) in column i.
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j <= g.ny; ++j) {
      for (int i = 0; i <= g.nx; ++i)
        edge_xy(i, j, k) = mean_voidage(g, eps_, i - 1, i, j - 1, j, k, k);
    }
  }
  for (int k = 0; k <= g.nz; ++k) {
    for (int j = 0; j <= g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i)
        edge_yz(i, j, k) = mean_voidage(g, eps_, i, i, j - 1, j, k - 1, k);
    }
  }
}

void GasSolver::predict_u(const GasField& f, double dt) {
  const GasGrid& g = grid_;
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  const double rho = properties_.density, mu = properties_.viscosity;
  const double nu = mu / rho;
  const double gx = settings_.gravity.x();
  const double plate = ghost_sign(settings_.front_back_walls);
  const std::vector<double>& u = f.u;
  const std::vector<double>& v = f.v;
  const std::vector<double>& w = f.w;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      u_star_[g.x_face(0, j, k)] = 0.0;
      u_star_[g.x_face(g.nx, j, k)] = 0.0;
      for (int i = 1; i < g.nx; ++i) {
        const std::size_t fu = g.x_face(i, j, k);
        const double uc = u[fu], uw = u[fu - 1], ue = u[fu + 1];
        const double us = k > 0 ? u[g.x_face(i, j, k - 1)] : -uc;        // u = 0 at the inlet
        const double un = k < g.nz - 1 ? u[g.x_face(i, j, k + 1)] : uc;  // ∂u/∂z = 0, outlet
        const double wbar = 0.25 * (w[g.z_face(i - 1, j, k)] + w[g.z_face(i, j, k)] +
                                    w[g.z_face(i - 1, j, k + 1)] + w[g.z_face(i, j, k + 1)]);
        double adv = advection(uc, uw, uc, ue, dx, nu) + advection(wbar, us, uc, un, dz, nu);
        double visc = (eps_[g.cell(i, j, k)] * (ue - uc) - eps_[g.cell(i - 1, j, k)] * (uc - uw)) /
                          (dx * dx) +
                      (edge_xz(i, j, k + 1) * (un - uc) - edge_xz(i, j, k) * (uc - us)) / (dz * dz);
        if (g.three_d()) {  // added last, so one cell thick is the sum of x and z to the bit
          const double ub = j > 0 ? u[g.x_face(i, j - 1, k)] : plate * uc;
          const double uf = j < g.ny - 1 ? u[g.x_face(i, j + 1, k)] : plate * uc;
          const double vbar = 0.25 * (v[g.y_face(i - 1, j, k)] + v[g.y_face(i, j, k)] +
                                      v[g.y_face(i - 1, j + 1, k)] + v[g.y_face(i, j + 1, k)]);
          adv += advection(vbar, ub, uc, uf, dy, nu);
          visc += (edge_xy(i, j + 1, k) * (uf - uc) - edge_xy(i, j, k) * (uc - ub)) / (dy * dy);
        }
        const double dpdx = (f.pressure[g.cell(i, j, k)] - f.pressure[g.cell(i - 1, j, k)]) / dx;
        const double ef = eps_u_[fu];
        const double rhs = ef * rho * (uc / dt - adv + gx) + mu * visc - dpdx + kv_u_[fu];
        const double lhs = ef * rho / dt + k_u_[fu];
        u_star_[fu] = rhs / lhs;
        a_u_[fu] = 1.0 / lhs;
      }
    }
  }
}

void GasSolver::predict_v(const GasField& f, double dt) {
  const GasGrid& g = grid_;
  std::fill(v_star_.begin(), v_star_.end(), 0.0);  // the plates, and every face one cell thick
  if (!g.three_d()) return;
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  const double rho = properties_.density, mu = properties_.viscosity;
  const double nu = mu / rho;
  const double gy = settings_.gravity.y();
  const double wall = ghost_sign(settings_.side_walls);
  const std::vector<double>& u = f.u;
  const std::vector<double>& v = f.v;
  const std::vector<double>& w = f.w;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 1; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fv = g.y_face(i, j, k);
        const double vc = v[fv];
        const double vs = v[g.y_face(i, j - 1, k)], vn = v[g.y_face(i, j + 1, k)];
        const double vw = i > 0 ? v[fv - 1] : wall * vc;
        const double ve = i < g.nx - 1 ? v[fv + 1] : wall * vc;
        const double vd = k > 0 ? v[g.y_face(i, j, k - 1)] : -vc;        // v = 0 at the inlet
        const double vu = k < g.nz - 1 ? v[g.y_face(i, j, k + 1)] : vc;  // ∂v/∂z = 0, outlet
        const double ubar = 0.25 * (u[g.x_face(i, j - 1, k)] + u[g.x_face(i + 1, j - 1, k)] +
                                    u[g.x_face(i, j, k)] + u[g.x_face(i + 1, j, k)]);
        const double wbar = 0.25 * (w[g.z_face(i, j - 1, k)] + w[g.z_face(i, j, k)] +
                                    w[g.z_face(i, j - 1, k + 1)] + w[g.z_face(i, j, k + 1)]);
        const double adv = advection(ubar, vw, vc, ve, dx, nu) + advection(vc, vs, vc, vn, dy, nu) +
                           advection(wbar, vd, vc, vu, dz, nu);
        const double visc =
            (edge_xy(i + 1, j, k) * (ve - vc) - edge_xy(i, j, k) * (vc - vw)) / (dx * dx) +
            (eps_[g.cell(i, j, k)] * (vn - vc) - eps_[g.cell(i, j - 1, k)] * (vc - vs)) /
                (dy * dy) +
            (edge_yz(i, j, k + 1) * (vu - vc) - edge_yz(i, j, k) * (vc - vd)) / (dz * dz);
        const double dpdy = (f.pressure[g.cell(i, j, k)] - f.pressure[g.cell(i, j - 1, k)]) / dy;
        const double ef = eps_v_[fv];
        const double rhs = ef * rho * (vc / dt - adv + gy) + mu * visc - dpdy + kv_v_[fv];
        const double lhs = ef * rho / dt + k_v_[fv];
        v_star_[fv] = rhs / lhs;
        a_v_[fv] = 1.0 / lhs;
      }
    }
  }
}

void GasSolver::predict_w(const GasField& f, double dt) {
  const GasGrid& g = grid_;
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  const double rho = properties_.density, mu = properties_.viscosity;
  const double nu = mu / rho;
  const double gz = settings_.gravity.z();
  const double wall = ghost_sign(settings_.side_walls);
  const double plate = ghost_sign(settings_.front_back_walls);
  const double u_in = settings_.inlet_superficial_velocity;
  const std::vector<double>& u = f.u;
  const std::vector<double>& v = f.v;
  const std::vector<double>& w = f.w;
  for (std::size_t c = 0; c < g.layer_cells(); ++c) {  // inlet
    const double u_f = inlet_profile_.empty() ? u_in : inlet_profile_[c];
    w_star_[c] = u_f / eps_w_[c];
  }
  for (int k = 1; k <= g.nz; ++k) {
    const bool top = k == g.nz;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fw = g.z_face(i, j, k);
        const double wc = w[fw];
        const double ws = w[g.z_face(i, j, k - 1)];
        const double wn = top ? wc : w[g.z_face(i, j, k + 1)];  // ∂w/∂z = 0 at the outlet
        const double ww = i > 0 ? w[fw - 1] : wall * wc;
        const double we = i < g.nx - 1 ? w[fw + 1] : wall * wc;
        const double ubar = top ? 0.5 * (u[g.x_face(i, j, k - 1)] + u[g.x_face(i + 1, j, k - 1)])
                                : 0.25 * (u[g.x_face(i, j, k - 1)] + u[g.x_face(i + 1, j, k - 1)] +
                                          u[g.x_face(i, j, k)] + u[g.x_face(i + 1, j, k)]);
        double adv = advection(ubar, ww, wc, we, dx, nu) + advection(wc, ws, wc, wn, dz, nu);
        const double eps_n = top ? 0.0 : eps_[g.cell(i, j, k)];
        double visc =
            (edge_xz(i + 1, j, k) * (we - wc) - edge_xz(i, j, k) * (wc - ww)) / (dx * dx) +
            (eps_n * (wn - wc) - eps_[g.cell(i, j, k - 1)] * (wc - ws)) / (dz * dz);
        if (g.three_d()) {  // added last, so one cell thick is the sum of x and z to the bit
          const double wb = j > 0 ? w[g.z_face(i, j - 1, k)] : plate * wc;
          const double wf = j < g.ny - 1 ? w[g.z_face(i, j + 1, k)] : plate * wc;
          const double vbar =
              top ? 0.5 * (v[g.y_face(i, j, k - 1)] + v[g.y_face(i, j + 1, k - 1)])
                  : 0.25 * (v[g.y_face(i, j, k - 1)] + v[g.y_face(i, j + 1, k - 1)] +
                            v[g.y_face(i, j, k)] + v[g.y_face(i, j + 1, k)]);
          adv += advection(vbar, wb, wc, wf, dy, nu);
          visc += (edge_yz(i, j + 1, k) * (wf - wc) - edge_yz(i, j, k) * (wc - wb)) / (dy * dy);
        }
        const double p_below = f.pressure[g.cell(i, j, k - 1)];
        const double dpdz = top ? (settings_.outlet_pressure - p_below) / (0.5 * dz)
                                : (f.pressure[g.cell(i, j, k)] - p_below) / dz;
        const double ef = eps_w_[fw];
        const double rhs = ef * rho * (wc / dt - adv + gz) + mu * visc - dpdz + kv_w_[fw];
        const double lhs = ef * rho / dt + k_w_[fw];
        w_star_[fw] = rhs / lhs;
        a_w_[fw] = 1.0 / lhs;
      }
    }
  }
}

bool GasSolver::assemble_and_factorize() {
  const GasGrid& g = grid_;
  PressureSystem& s = *system_;
  const double area_x = g.dz() * g.dy(), area_y = g.dx() * g.dz(), area_z = g.dx() * g.dy();
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 1; i < g.nx; ++i) {
        const std::size_t fu = g.x_face(i, j, k);
        s.coef_x_new[fu] = eps_u_[fu] * a_u_[fu] * area_x / g.dx();
      }
      if (j == 0) continue;
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fv = g.y_face(i, j, k);
        s.coef_y_new[fv] = eps_v_[fv] * a_v_[fv] * area_y / g.dy();
      }
    }
  }
  for (int k = 1; k <= g.nz; ++k) {
    const double h = k == g.nz ? 0.5 * g.dz() : g.dz();
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fw = g.z_face(i, j, k);
        s.coef_z_new[fw] = eps_w_[fw] * a_w_[fw] * area_z / h;
      }
    }
  }
  if (s.factorized && s.coef_x_new == s.coef_x && s.coef_y_new == s.coef_y &&
      s.coef_z_new == s.coef_z)
    return true;

  double* value = s.matrix.valuePtr();
  std::fill(value, value + s.matrix.nonZeros(), 0.0);
  const auto add_face = [&](std::size_t a, std::size_t b, int off, double t) {
    value[s.diag[s.row[a]]] += t;
    value[s.diag[s.row[b]]] += t;
    value[off] -= t;
  };
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 1; i < g.nx; ++i) {
        const std::size_t fu = g.x_face(i, j, k);
        add_face(g.cell(i - 1, j, k), g.cell(i, j, k), s.x_off[fu], s.coef_x_new[fu]);
      }
    }
  }
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 1; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fv = g.y_face(i, j, k);
        add_face(g.cell(i, j - 1, k), g.cell(i, j, k), s.y_off[fv], s.coef_y_new[fv]);
      }
    }
  }
  for (int k = 1; k <= g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fw = g.z_face(i, j, k);
        const double t = s.coef_z_new[fw];
        if (k == g.nz) {  // outlet: Dirichlet φ = 0 at the face
          value[s.diag[s.row[g.cell(i, j, k - 1)]]] += t;
          continue;
        }
        add_face(g.cell(i, j, k - 1), g.cell(i, j, k), s.z_off[fw], t);
      }
    }
  }
  if (s.iterative) {
    s.cg.compute(s.matrix);
    s.factorized = s.cg.info() == Eigen::Success;
  } else {
    s.ldlt.factorize(s.matrix);
    s.factorized = s.ldlt.info() == Eigen::Success;
  }
  std::swap(s.coef_x, s.coef_x_new);
  std::swap(s.coef_y, s.coef_y_new);
  std::swap(s.coef_z, s.coef_z_new);
  return s.factorized;
}

void GasSolver::pressure_rhs(double dt) {
  const GasGrid& g = grid_;
  PressureSystem& s = *system_;
  const double area_x = g.dz() * g.dy(), area_y = g.dx() * g.dz(), area_z = g.dx() * g.dy();
  const double volume_rate = g.cell_volume() / dt;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.cell(i, j, k);
        const std::size_t w0 = g.x_face(i, j, k), e0 = g.x_face(i + 1, j, k);
        const std::size_t s0 = g.z_face(i, j, k), n0 = g.z_face(i, j, k + 1);
        double out = (eps_u_[e0] * u_star_[e0] - eps_u_[w0] * u_star_[w0]) * area_x +
                     (eps_w_[n0] * w_star_[n0] - eps_w_[s0] * w_star_[s0]) * area_z;
        if (g.three_d()) {
          const std::size_t f0 = g.y_face(i, j, k), b0 = g.y_face(i, j + 1, k);
          out += (eps_v_[b0] * v_star_[b0] - eps_v_[f0] * v_star_[f0]) * area_y;
        }
        s.rhs[s.row[c]] = -(out + (eps_[c] - eps_old_[c]) * volume_rate);
      }
    }
  }
}

bool GasSolver::solve_pressure() {
  PressureSystem& s = *system_;
  if (!s.iterative) {
    s.phi = s.ldlt.solve(s.rhs);
    return true;
  }
  s.phi = s.cg.solve(s.rhs);
  return s.cg.info() == Eigen::Success;
}

void GasSolver::correct(GasField& f) const {
  const GasGrid& g = grid_;
  const PressureSystem& s = *system_;
  const auto phi = [&](int i, int j, int k) { return s.phi[s.row[g.cell(i, j, k)]]; };
  const double dx = g.dx(), dy = g.dy(), dz = g.dz();
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      f.u[g.x_face(0, j, k)] = 0.0;
      f.u[g.x_face(g.nx, j, k)] = 0.0;
      for (int i = 1; i < g.nx; ++i) {
        const std::size_t fu = g.x_face(i, j, k);
        f.u[fu] = u_star_[fu] - a_u_[fu] * (phi(i, j, k) - phi(i - 1, j, k)) / dx;
      }
    }
  }
  std::fill(f.v.begin(), f.v.end(), 0.0);
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 1; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fv = g.y_face(i, j, k);
        f.v[fv] = v_star_[fv] - a_v_[fv] * (phi(i, j, k) - phi(i, j - 1, k)) / dy;
      }
    }
  }
  for (std::size_t c = 0; c < g.layer_cells(); ++c) f.w[c] = w_star_[c];  // inlet
  for (int k = 1; k <= g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t fw = g.z_face(i, j, k);
        const double grad = k == g.nz ? (0.0 - phi(i, j, k - 1)) / (0.5 * dz)
                                      : (phi(i, j, k) - phi(i, j, k - 1)) / dz;
        f.w[fw] = w_star_[fw] - a_w_[fw] * grad;
      }
    }
  }
  for (std::size_t c = 0; c < g.cells(); ++c) f.pressure[c] += s.phi[s.row[c]];
}

namespace {

std::string cell_counts(const GasGrid& g) {
  return std::to_string(g.nx) + " x " + std::to_string(g.ny) + " x " + std::to_string(g.nz);
}

}  // namespace

Status GasSolver::step(GasField& field, const MomentumExchange& exchange, double dt) {
  const GasGrid& g = grid_;
  if (!system_) {
    return Error{"gas grid must have at least one cell in x, y and z, got " + cell_counts(g)};
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    return Error{"gas time step must be positive and finite, got " + params::format_number(dt)};
  }
  if (field.grid != g || field.u.size() != g.x_faces() || field.v.size() != g.y_faces() ||
      field.w.size() != g.z_faces() || field.pressure.size() != g.cells() ||
      field.voidage.size() != g.cells() || field.voidage_old.size() != g.cells()) {
    return Error{"gas field does not match the solver's grid of " + cell_counts(g) + " cells"};
  }
  if (!inlet_profile_.empty() && inlet_profile_.size() != g.layer_cells()) {
    return Error{"inlet profile must have one velocity per distributor face (" +
                 std::to_string(g.layer_cells()) + "), got " +
                 std::to_string(inlet_profile_.size())};
  }
  const bool particles = !exchange.coefficient.empty();
  if (particles && (exchange.coefficient.size() != g.cells() ||
                    exchange.particle_momentum_x.size() != g.cells() ||
                    exchange.particle_momentum_y.size() != g.cells() ||
                    exchange.particle_momentum_z.size() != g.cells())) {
    return Error{"momentum exchange must have one value per gas cell (" +
                 std::to_string(g.cells()) + "), got " +
                 std::to_string(exchange.coefficient.size())};
  }
  face_coefficients(field, exchange);
  predict_u(field, dt);
  predict_v(field, dt);
  predict_w(field, dt);
  if (!assemble_and_factorize()) {
    return Error{
        "gas pressure matrix is not positive definite (non-finite voidage, drag or "
        "time step?)"};
  }
  pressure_rhs(dt);
  if (!solve_pressure()) {
    return Error{"gas pressure equation did not converge in " +
                 std::to_string(system_->cg.iterations()) + " conjugate-gradient iterations"};
  }
  if (!system_->phi.allFinite()) return Error{"gas pressure correction is not finite"};
  correct(field);
  return {};
}

}  // namespace hotbed::gas
