#pragma once
// The calling thread's share of n items inside an OpenMP parallel region (all of them outside
// one): contiguous, of equal sizes, and the same in every loop of the region over the same n.
// Passes over the spheres that each touch only their own sphere can therefore follow each
// other in one region without a barrier between them.

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cstdint>

namespace hotbed::sim {

struct ThreadShare {
  int begin = 0, end = 0;
};

inline ThreadShare thread_share(int n) {
#ifdef _OPENMP
  const std::int64_t t = omp_get_thread_num(), threads = omp_get_num_threads();
#else
  const std::int64_t t = 0, threads = 1;
#endif
  return {static_cast<int>(n * t / threads), static_cast<int>(n * (t + 1) / threads)};
}

}  // namespace hotbed::sim
