// This machine's memory bandwidth, for the "how far from the limit" line of
// docs/performance.md: the STREAM triad a[i] = b[i] + s c[i] over three arrays far larger than
// the caches (3 × 64 MiB by default), each thread on its own contiguous share, best of REPS
// passes. Counted as STREAM counts it: 24 bytes per element (two reads, one write).
// Also the same triad on arrays the size of the dense bed's columns (about 1 MiB), which stay
// in the caches: the bandwidth the 5000-sphere benchmark can draw on.
//
// usage: memory_bandwidth THREADS [MIB_PER_ARRAY] [REPS]
// prints: memory_bandwidth <threads> <dram_gb_per_s> <cache_gb_per_s>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double triad_gb_per_s(std::size_t n, int threads, int reps) {
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  if (a[n / 2] != 7.0) std::fprintf(stderr, "triad went wrong\n");
  return 24.0 * static_cast<double>(n) / best * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s THREADS [MIB_PER_ARRAY] [REPS]\n", argv[0]);
    return 2;
  }
  const int threads = std::max(1, std::atoi(argv[1]));
  const std::size_t mib = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 64;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 10;
  const double dram = triad_gb_per_s(mib * 1024 * 1024 / sizeof(double), threads, reps);
  // 1 MiB in all (three arrays of 44,000 doubles), repeated so the timing is not the clock's.
  const double cache = triad_gb_per_s(44'000, threads, 2000);
  std::printf("memory_bandwidth %d %.1f %.1f\n", threads, dram, cache);
  return 0;
}
