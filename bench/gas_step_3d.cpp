// The cost of one CFD step of the gas on grids of growing size (docs/performance.md, "The gas
// in three dimensions"): GasSolver::step and GasEnergySolver::step, as the engine calls them,
// on an nx × ny × nz grid of 3 mm cells whose voidage is a bed (ε 0.45 below half the height,
// 1 above) moving a little every step, the drag of that bed in every cell below, the inlet at
// 0.75 m/s. One cell thick (ny = 1) it runs the factorisation, more than one the
// conjugate gradients: the same code as a run.
//
// usage: gas_step_3d NX NY NZ [STEPS]
// prints: gas_step_3d <cells> <ms per gas step> <ms per energy step>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hotbed/energy/gas_energy_solver.h"
#include "hotbed/gas/gas_solver.h"

using namespace hotbed;

namespace {

constexpr double kCell = 3e-3;  // [m]
constexpr double kDt = 1e-4;    // [s]

// The bed of step n: ε 0.45 below half the height, with a ripple that moves with n.
void bed(const gas::GasGrid& g, int n, gas::GasField& f, gas::MomentumExchange& m) {
  f.voidage_old = f.voidage;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.cell(i, j, k);
        const bool inside = k < g.nz / 2;
        f.voidage[c] =
            inside ? 0.45 + 0.05 * std::sin(0.3 * i + 0.2 * j + 0.1 * k + 0.05 * n) : 1.0;
        m.coefficient[c] = inside ? 2e4 : 0.0;
        m.particle_momentum_z[c] = inside ? 2e4 * 0.01 : 0.0;
      }
  if (n == 0) f.voidage_old = f.voidage;  // the bed as it is, as the engine's first gas step
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: gas_step_3d NX NY NZ [STEPS]\n");
    return 2;
  }
  const int nx = std::atoi(argv[1]), ny = std::atoi(argv[2]), nz = std::atoi(argv[3]);
  const int steps = argc > 4 ? std::atoi(argv[4]) : 20;
  const gas::GasGrid g{nx, nz, nx * kCell, nz * kCell, ny * kCell, ny};
  const gas::GasProperties air{0.9213, 1.85e-5, 0.029, 1800.0};
  gas::GasSolverSettings s;
  s.inlet_superficial_velocity = 0.75;
  gas::GasSolver solver(g, air, s);
  energy::GasEnergySolver energy(g, air.density, air.heat_capacity, air.conductivity, 0.75, 383.15,
                                 0.3);
  gas::GasField f = solver.initial_field();
  gas::MomentumExchange m(g.cells());
  const std::vector<double> uptake(g.cells(), 1e4);
  double gas_s = 0.0, energy_s = 0.0;
  for (int n = 0; n <= steps; ++n) {
    bed(g, n, f, m);
    const auto t0 = std::chrono::steady_clock::now();
    if (Status st = solver.step(f, m, kDt); !st.ok()) {
      std::fprintf(stderr, "%s\n", st.error().message.c_str());
      return 1;
    }
    const auto t1 = std::chrono::steady_clock::now();
    if (Status st = energy.step(f, uptake, kDt); !st.ok()) {
      std::fprintf(stderr, "%s\n", st.error().message.c_str());
      return 1;
    }
    const auto t2 = std::chrono::steady_clock::now();
    if (n == 0) continue;  // the first step sets up the factorisation's pattern
    gas_s += std::chrono::duration<double>(t1 - t0).count();
    energy_s += std::chrono::duration<double>(t2 - t1).count();
  }
  std::printf("gas_step_3d %zu %.3f %.3f\n", g.cells(), 1e3 * gas_s / steps,
              1e3 * energy_s / steps);
  return 0;
}
