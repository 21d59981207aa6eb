// PHYSICS.md §9.3: the Verlet list equals the brute-force pair set exactly, through many
// rebuilds, and between rebuilds it holds every touching pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include "hotbed/core/rng.h"
#include "hotbed/neighbor/cell_grid.h"
#include "hotbed/neighbor/verlet_list.h"

#ifdef _OPENMP
#include <omp.h>
#endif

using hotbed::Rng;
using hotbed::Vec3;
using hotbed::neighbor::brute_force_pairs;
using hotbed::neighbor::CellGrid;
using hotbed::neighbor::VerletList;

namespace {

std::set<std::pair<int, int>> listed_pairs(const VerletList& list) {
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < list.particles(); ++i)
    for (int j : list.neighbors_of(i)) {
      EXPECT_GT(j, i) << "half list stores each pair under its lower index";
      EXPECT_TRUE(pairs.emplace(i, j).second) << "pair listed twice: " << i << "," << j;
    }
  return pairs;
}

std::set<std::pair<int, int>> as_set(const std::vector<std::pair<int, int>>& v) {
  return {v.begin(), v.end()};
}

// A dense polydisperse cloud in a thin box, some spheres outside the grid box.
struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
};

Cloud make_cloud(int n, std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  for (int i = 0; i < n; ++i) {
    c.r.push_back(rng.uniform() < 0.5 ? 0.5e-3 : 0.4e-3);
    c.x.emplace_back(rng.uniform(0.0, 0.02), rng.uniform(0.0, 0.001), rng.uniform(-0.002, 0.03));
  }
  return c;
}

}  // namespace

TEST(CellGrid, ClampsOutsidePointsIntoBoundaryCells) {
  CellGrid grid(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.25);
  EXPECT_EQ(grid.cells_x(), 4);
  EXPECT_EQ(grid.cell_of(Vec3(-5, 0.1, 0.1)), grid.cell_of(Vec3(0.01, 0.1, 0.1)));
  EXPECT_EQ(grid.cell_of(Vec3(1e300, 0.1, 0.1)), grid.cell_of(Vec3(0.99, 0.1, 0.1)));
  std::vector<Vec3> x{Vec3(0.9, 0.9, 0.9), Vec3(0.1, 0.1, 0.1), Vec3(0.12, 0.1, 0.1)};
  grid.bin(x);
  const auto first = grid.particles_in(grid.cell_of(x[1]));
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0], 1);
  EXPECT_EQ(first[1], 2);
}

TEST(VerletList, EqualsBruteForceAtBuild) {
  const Cloud c = make_cloud(1500, 7);
  VerletList list(Vec3(0, 0, 0), Vec3(0.02, 0.001, 0.03), 1e-4);
  list.build(c.x, c.r);
  const auto expected = as_set(brute_force_pairs(c.x, c.r, 1e-4));
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(listed_pairs(list), expected);
}

TEST(VerletList, EqualsBruteForceThroughManyRebuilds) {
  Cloud c = make_cloud(800, 11);
  const double skin = 1e-4;
  VerletList list(Vec3(0, 0, 0), Vec3(0.02, 0.001, 0.03), skin);
  list.build(c.x, c.r);
  Rng rng(3);
  std::vector<Vec3> drift(c.x.size());
  for (auto& d : drift) d = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  int rebuilds = 0;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t i = 0; i < c.x.size(); ++i) c.x[i] += 4e-6 * drift[i];
    hotbed::Vec3Column positions;
    positions.assign(std::span<const Vec3>(c.x));
    if (list.needs_rebuild(positions)) {
      list.build(c.x, c.r);
      ++rebuilds;
      ASSERT_EQ(listed_pairs(list), as_set(brute_force_pairs(c.x, c.r, skin))) << "step " << step;
    }
    // Between builds every touching pair must still be listed.
    const auto listed = listed_pairs(list);
    for (const auto& pr : brute_force_pairs(c.x, c.r, 0.0))
      ASSERT_TRUE(listed.count(pr)) << "touching pair missing at step " << step;
  }
  EXPECT_GE(rebuilds, 10);
}

TEST(VerletList, IndependentOfThreadCountInOrder) {
  const Cloud c = make_cloud(1000, 5);
  VerletList a(Vec3(0, 0, 0), Vec3(0.02, 0.001, 0.03), 1e-4);
  VerletList b(Vec3(0, 0, 0), Vec3(0.02, 0.001, 0.03), 1e-4);
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  a.build(c.x, c.r);
#ifdef _OPENMP
  omp_set_num_threads(2);
#endif
  b.build(c.x, c.r);
  EXPECT_EQ(a.offsets(), b.offsets());
  EXPECT_EQ(a.neighbors(), b.neighbors());
}
