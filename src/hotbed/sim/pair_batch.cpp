#include "hotbed/sim/pair_batch.h"

// Each ISA's kernel, from sim/isa/pair_batch_kernel.cpp; HOTBED_HAVE_AVX2 / HOTBED_HAVE_AVX512
// say which were built (x86-64 only), HOTBED_FORCED_ISA which one the build forces, if any.
namespace hotbed::sim {
#define HOTBED_DECLARE_KERNEL(ns)                                                             \
  namespace ns {                                                                              \
  void evaluate_pair_batch(const contact::LawChoice& law, const contact::PairCoefficients& c, \
                           PairBatch& batch, int n, double dt);                               \
  }
HOTBED_DECLARE_KERNEL(baseline)
#ifdef HOTBED_HAVE_AVX2
HOTBED_DECLARE_KERNEL(avx2)
#endif
#ifdef HOTBED_HAVE_AVX512
HOTBED_DECLARE_KERNEL(avx512)
#endif
#undef HOTBED_DECLARE_KERNEL

std::string_view isa_name(Isa isa) {
  switch (isa) {
    case Isa::kAvx2:
      return "avx2";
    case Isa::kAvx512:
      return "avx512";
    default:
      return "baseline";
  }
}

Isa selected_isa() {
  const std::string_view forced = HOTBED_FORCED_ISA;
  if (forced == "baseline") return Isa::kBaseline;
  if (forced == "avx2") return Isa::kAvx2;
  if (forced == "avx512") return Isa::kAvx512;
#if defined(__x86_64__) && defined(HOTBED_HAVE_AVX512)
  if (__builtin_cpu_supports("x86-64-v4")) return Isa::kAvx512;
#endif
#if defined(__x86_64__) && defined(HOTBED_HAVE_AVX2)
  if (__builtin_cpu_supports("x86-64-v3")) return Isa::kAvx2;
#endif
  return Isa::kBaseline;
}

PairBatchKernel pair_batch_kernel(Isa isa) {
  switch (isa) {
#ifdef HOTBED_HAVE_AVX512
    case Isa::kAvx512:
      return &avx512::evaluate_pair_batch;
#endif
#ifdef HOTBED_HAVE_AVX2
    case Isa::kAvx2:
      return &avx2::evaluate_pair_batch;
#endif
    default:
      return &baseline::evaluate_pair_batch;
  }
}

}  // namespace hotbed::sim
