// The run-time choice of the per-ISA kernels (isa.h): each ISA's entry points, from
// sim/isa/*.cpp; HOTBED_HAVE_AVX2 / HOTBED_HAVE_AVX512 say which were built (x86-64 only),
// HOTBED_FORCED_ISA which one the build forces, if any.

#include "hotbed/sim/isa.h"
#include "hotbed/sim/pair_batch.h"
#include "hotbed/sim/plate_walls.h"
#include "hotbed/sim/sphere_passes.h"

namespace hotbed::sim {
#define HOTBED_DECLARE_KERNELS(ns)                                                                 \
  namespace ns {                                                                                   \
  void evaluate_pair_batch(const contact::LawChoice& law, const contact::PairCoefficients& c,      \
                           PairBatch& batch, int n, double dt);                                    \
  void add_plate_contacts(const contact::LawChoice& law, const contact::PairCoefficients& c,       \
                          const contact::Wall& wall, const PlateSpheres& s, double dt);            \
  bool first_half(const SphereColumns& c, const DriftCheck& check, int begin, int end, double dt); \
  void gravity_and_kick(const SphereColumns& c, const double* g, bool kick, int begin, int end,    \
                        double dt);                                                                \
  void kick(const SphereColumns& c, int begin, int end, double dt);                                \
  }
HOTBED_DECLARE_KERNELS(baseline)
#ifdef HOTBED_HAVE_AVX2
HOTBED_DECLARE_KERNELS(avx2)
#endif
#ifdef HOTBED_HAVE_AVX512
HOTBED_DECLARE_KERNELS(avx512)
#endif
#undef HOTBED_DECLARE_KERNELS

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

// Picks ns::entry for the ISA, the baseline one where that ISA was not built.
#ifdef HOTBED_HAVE_AVX512
#define HOTBED_AVX512_CASE(entry) \
  case Isa::kAvx512:              \
    return &avx512::entry;
#else
#define HOTBED_AVX512_CASE(entry)
#endif
#ifdef HOTBED_HAVE_AVX2
#define HOTBED_AVX2_CASE(entry) \
  case Isa::kAvx2:              \
    return &avx2::entry;
#else
#define HOTBED_AVX2_CASE(entry)
#endif
#define HOTBED_PICK(isa, entry) \
  switch (isa) {                \
    HOTBED_AVX512_CASE(entry)   \
    HOTBED_AVX2_CASE(entry)     \
    default:                    \
      return &baseline::entry;  \
  }

PairBatchKernel pair_batch_kernel(Isa isa){HOTBED_PICK(isa, evaluate_pair_batch)}

PlateWallKernel plate_wall_kernel(Isa isa) {
  HOTBED_PICK(isa, add_plate_contacts)
}

namespace {
decltype(SpherePassKernels::first_half) first_half_kernel(Isa isa) { HOTBED_PICK(isa, first_half) }
decltype(SpherePassKernels::gravity_and_kick) gravity_kernel(Isa isa) {
  HOTBED_PICK(isa, gravity_and_kick)
}
decltype(SpherePassKernels::kick) kick_kernel(Isa isa) { HOTBED_PICK(isa, kick) }
}  // namespace

SpherePassKernels sphere_pass_kernels(Isa isa) {
  return {first_half_kernel(isa), gravity_kernel(isa), kick_kernel(isa)};
}

}  // namespace hotbed::sim
