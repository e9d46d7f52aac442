#include "normal_batch.h"

#include "cpu_lanes.h"
#include "lanes_with_redo.h"
#include "normal_batch_avx2.h"
#include "rng.h"

namespace sidestep {

void batch_standard_normal(const std::uint64_t* keys, std::uint64_t counter, double* out,
                           std::size_t n) {
  std::size_t k = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx2())
    k = lanes_with_redo(
        n,
        [&](std::size_t b, std::size_t count, std::uint32_t* redo, std::size_t& redo_count) {
          return avx2::standard_normal_rectangles(keys + b, counter, out + b, count, redo, redo_count);
        },
        // the wedges and the tail: the scalar code
        [&](std::size_t q) { out[q] = standard_normal(keys[q], counter); });
#endif
  for (; k < n; ++k) out[k] = standard_normal(keys[k], counter);
}

}  // namespace sidestep
