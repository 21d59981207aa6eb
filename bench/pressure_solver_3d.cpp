// The gas's pressure-correction equation on 3-D grids (for fully 3-D beds): what the present
// solver, a sparse LDLᵀ factorisation in the natural ordering, costs when the grid gains a y
// dimension, against a fill-reducing ordering and against preconditioned conjugate gradients
// (incomplete Cholesky, Jacobi, and hypre's BoomerAMG where the build has it).
//
//   A φ = b,  A_cc = Σ_f T_f,  A_cn = −T_f,  T_f = ε_f A_f / h_f   (7-point, SPD)
//
// ε per cell uniform in [0.4, 1] (a bubbling bed's range), ε_f the mean of its two cells,
// walls closed (no flux), the outlet a Dirichlet face at h_f = dz/2 (φ = 0), as in
// gas/gas_solver.cpp. b random. Each solver is timed on the same matrix: its setup (ordering
// and factorisation, or preconditioner) and its solve to a relative residual of 1e-8, from
// zero and from the previous solution of a slightly changed system (ε moved by 1 %, the
// change of one CFD step), which is what a run pays every step.
//
// usage: pressure_solver_3d NX NY NZ [repeats]      one line per solver, CSV
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#ifdef HOTBED_BENCH_HYPRE
#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>
#endif

namespace {

using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Grid {
  int nx, ny, nz;
  double dx, dy, dz;
  int cell(int i, int j, int k) const { return i + nx * (j + ny * k); }
  int cells() const { return nx * ny * nz; }
};

// The full symmetric matrix of the grid with voidage `eps` (both triangles).
Matrix assemble(const Grid& g, const std::vector<double>& eps) {
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(7 * static_cast<std::size_t>(g.cells()));
  std::vector<double> diag(g.cells(), 0.0);
  auto face = [&](int a, int b, double area, double h) {
    const double tf = 0.5 * (eps[a] + eps[b]) * area / h;
    t.emplace_back(a, b, -tf);
    t.emplace_back(b, a, -tf);
    diag[a] += tf;
    diag[b] += tf;
  };
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int c = g.cell(i, j, k);
        if (i > 0) face(g.cell(i - 1, j, k), c, g.dy * g.dz, g.dx);
        if (j > 0) face(g.cell(i, j - 1, k), c, g.dx * g.dz, g.dy);
        if (k > 0) face(g.cell(i, j, k - 1), c, g.dx * g.dy, g.dz);
        if (k == g.nz - 1) diag[c] += eps[c] * g.dx * g.dy / (0.5 * g.dz);  // the outlet
      }
  for (int c = 0; c < g.cells(); ++c) t.emplace_back(c, c, diag[c]);
  Matrix a(g.cells(), g.cells());
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

struct Timing {
  double setup_s = 0.0, solve_s = 0.0, step_s = 0.0;  ///< step: setup + warm solve, changed A
  long iterations = 0, step_iterations = 0;
  double factor_nonzeros = 0.0;  ///< entries of L (direct) or of the preconditioner
  double residual = 0.0;
};

double relative_residual(const Matrix& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (a * x - b).norm() / b.norm();
}

template <typename Ordering>
Timing direct(const Matrix& a, const Matrix& a_next, const Eigen::VectorXd& b) {
  Timing out;
  const Matrix upper = a.triangularView<Eigen::Upper>();
  Eigen::SimplicialLDLT<Matrix, Eigen::Upper, Ordering> ldlt;
  auto t0 = Clock::now();
  ldlt.analyzePattern(upper);
  ldlt.factorize(upper);
  out.setup_s = seconds_since(t0);
  t0 = Clock::now();
  const Eigen::VectorXd x = ldlt.solve(b);
  out.solve_s = seconds_since(t0);
  out.residual = relative_residual(a, x, b);
  out.factor_nonzeros = static_cast<double>(ldlt.matrixL().nestedExpression().nonZeros());
  // A step: the pattern is kept, the values change, so factorise again and solve.
  const Matrix upper_next = a_next.triangularView<Eigen::Upper>();
  t0 = Clock::now();
  ldlt.factorize(upper_next);
  const Eigen::VectorXd y = ldlt.solve(b);
  out.step_s = seconds_since(t0);
  (void)y;
  return out;
}

template <typename Preconditioner>
Timing krylov(const Matrix& a, const Matrix& a_next, const Eigen::VectorXd& b) {
  Timing out;
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg;
  cg.setTolerance(1e-8);
  cg.setMaxIterations(20000);
  auto t0 = Clock::now();
  cg.compute(a);
  out.setup_s = seconds_since(t0);
  t0 = Clock::now();
  const Eigen::VectorXd x = cg.solve(b);
  out.solve_s = seconds_since(t0);
  out.iterations = cg.iterations();
  out.residual = relative_residual(a, x, b);
  t0 = Clock::now();
  cg.compute(a_next);
  const Eigen::VectorXd y = cg.solveWithGuess(b, x);
  out.step_s = seconds_since(t0);
  out.step_iterations = cg.iterations();
  return out;
}

#ifdef HOTBED_BENCH_HYPRE
// PCG preconditioned by one BoomerAMG V-cycle (HMIS coarsening, extended+i interpolation,
// symmetric Gauss–Seidel smoothing: hypre's usual choice for 3-D Poisson problems).
Timing boomeramg(const Matrix& a, const Matrix& a_next, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.rows());
  auto ij_matrix = [&](const Matrix& m) {
    HYPRE_IJMatrix ij;
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &ij);
    HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
    HYPRE_IJMatrixInitialize(ij);
    // Column-major storage of a symmetric matrix: column c is row c.
    for (int c = 0; c < n; ++c) {
      std::vector<int> cols;
      std::vector<double> values;
      for (Matrix::InnerIterator it(m, c); it; ++it) {
        cols.push_back(static_cast<int>(it.row()));
        values.push_back(it.value());
      }
      int count = static_cast<int>(cols.size());
      HYPRE_IJMatrixSetValues(ij, 1, &count, &c, cols.data(), values.data());
    }
    HYPRE_IJMatrixAssemble(ij);
    return ij;
  };
  auto ij_vector = [&](const Eigen::VectorXd& v) {
    HYPRE_IJVector ij;
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &ij);
    HYPRE_IJVectorSetObjectType(ij, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ij);
    std::vector<int> rows(n);
    for (int i = 0; i < n; ++i) rows[i] = i;
    HYPRE_IJVectorSetValues(ij, n, rows.data(), v.data());
    HYPRE_IJVectorAssemble(ij);
    return ij;
  };
  Timing out;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int pass = 0; pass < 2; ++pass) {
    HYPRE_IJMatrix ij_a = ij_matrix(pass == 0 ? a : a_next);
    HYPRE_IJVector ij_b = ij_vector(b), ij_x = ij_vector(x);
    HYPRE_ParCSRMatrix par_a;
    HYPRE_ParVector par_b, par_x;
    HYPRE_IJMatrixGetObject(ij_a, reinterpret_cast<void**>(&par_a));
    HYPRE_IJVectorGetObject(ij_b, reinterpret_cast<void**>(&par_b));
    HYPRE_IJVectorGetObject(ij_x, reinterpret_cast<void**>(&par_x));
    HYPRE_Solver pcg, amg;
    HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &pcg);
    HYPRE_PCGSetTol(pcg, 1e-8);
    HYPRE_PCGSetMaxIter(pcg, 500);
    HYPRE_PCGSetTwoNorm(pcg, 1);
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
    HYPRE_BoomerAMGSetRelaxType(amg, 6);     // symmetric hybrid Gauss–Seidel
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    auto t0 = Clock::now();
    HYPRE_ParCSRPCGSetup(pcg, par_a, par_b, par_x);
    const double setup = seconds_since(t0);
    t0 = Clock::now();
    HYPRE_ParCSRPCGSolve(pcg, par_a, par_b, par_x);
    const double solve = seconds_since(t0);
    HYPRE_Int iterations = 0;
    HYPRE_PCGGetNumIterations(pcg, &iterations);
    std::vector<int> rows(n);
    for (int i = 0; i < n; ++i) rows[i] = i;
    HYPRE_IJVectorGetValues(ij_x, n, rows.data(), x.data());
    if (pass == 0) {
      out.setup_s = setup;
      out.solve_s = solve;
      out.iterations = iterations;
      out.residual = relative_residual(a, x, b);
    } else {
      out.step_s = setup + solve;
      out.step_iterations = iterations;
    }
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_ParCSRPCGDestroy(pcg);
    HYPRE_IJMatrixDestroy(ij_a);
    HYPRE_IJVectorDestroy(ij_b);
    HYPRE_IJVectorDestroy(ij_x);
  }
  return out;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s NX NY NZ [repeats]\n", argv[0]);
    return 2;
  }
#ifdef HOTBED_BENCH_HYPRE
  MPI_Init(&argc, &argv);
  HYPRE_Init();
#endif
  const Grid g{std::atoi(argv[1]),        std::atoi(argv[2]),        std::atoi(argv[3]),
               0.06 / std::atoi(argv[1]), 0.01 / std::atoi(argv[2]), 0.24 / std::atoi(argv[3])};
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> voidage(0.4, 1.0), jitter(0.99, 1.01);
  std::normal_distribution<double> normal;
  std::vector<double> eps(g.cells()), eps_next(g.cells());
  for (int c = 0; c < g.cells(); ++c) {
    eps[c] = voidage(rng);
    eps_next[c] = std::min(1.0, eps[c] * jitter(rng));
  }
  Eigen::VectorXd b(g.cells());
  for (int c = 0; c < g.cells(); ++c) b[c] = normal(rng);
  const Matrix a = assemble(g, eps), a_next = assemble(g, eps_next);

  std::vector<std::pair<std::string, std::function<Timing()>>> solvers = {
      {"ldlt_natural", [&] { return direct<Eigen::NaturalOrdering<int>>(a, a_next, b); }},
      {"ldlt_amd", [&] { return direct<Eigen::AMDOrdering<int>>(a, a_next, b); }},
      {"cg_incomplete_cholesky",
       [&] { return krylov<Eigen::IncompleteCholesky<double, Eigen::Lower>>(a, a_next, b); }},
      {"cg_jacobi", [&] { return krylov<Eigen::DiagonalPreconditioner<double>>(a, a_next, b); }},
#ifdef HOTBED_BENCH_HYPRE
      {"pcg_boomeramg", [&] { return boomeramg(a, a_next, b); }},
#endif
  };
  std::printf(
      "cells,nx,ny,nz,solver,setup_s,solve_s,step_s,iterations,step_iterations,"
      "factor_nonzeros,relative_residual\n");
  for (const auto& [name, run] : solvers) {
    // Skip the natural-ordering factorisation where its fill (cells × nx·ny) passes ~2 GB.
    if (name == "ldlt_natural" && double(g.cells()) * g.nx * g.ny > 2.5e8) {
      std::printf("%d,%d,%d,%d,%s,skipped: fill %.2g entries\n", g.cells(), g.nx, g.ny, g.nz,
                  name.c_str(), double(g.cells()) * g.nx * g.ny);
      continue;
    }
    Timing best;
    for (int r = 0; r < repeats; ++r) {
      const Timing t = run();
      if (r == 0 || t.setup_s + t.solve_s < best.setup_s + best.solve_s) best = t;
    }
    std::printf("%d,%d,%d,%d,%s,%.4g,%.4g,%.4g,%ld,%ld,%.4g,%.2g\n", g.cells(), g.nx, g.ny, g.nz,
                name.c_str(), best.setup_s, best.solve_s, best.step_s, best.iterations,
                best.step_iterations, best.factor_nonzeros, best.residual);
    std::fflush(stdout);
  }
#ifdef HOTBED_BENCH_HYPRE
  HYPRE_Finalize();
  MPI_Finalize();
#endif
  return 0;
}
