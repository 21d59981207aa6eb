#include "hotbed/sim/run.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hotbed::sim {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
#ifdef _OPENMP
  return omp_get_num_procs();
#else
  return 1;
#endif
}

}  // namespace hotbed::sim
