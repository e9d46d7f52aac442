#include "normal_batch.h"

#include <cmath>

#include "cpu_lanes.h"
#include "normal_batch_avx2.h"
#include "rng.h"

namespace sidestep {

void batch_standard_normal(const std::uint64_t* keys, std::uint64_t counter, double* out,
                           std::size_t n) {
  std::size_t k = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx2()) {
    k = avx2::standard_normal_rectangles(keys, counter, out, n);
    for (std::size_t q = 0; q < k; ++q)  // the wedges and the tail: a draw is never NaN
      if (std::isnan(out[q])) out[q] = standard_normal(keys[q], counter);
  }
#endif
  for (; k < n; ++k) out[k] = standard_normal(keys[k], counter);
}

}  // namespace sidestep
