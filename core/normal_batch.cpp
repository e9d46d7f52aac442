#include "normal_batch.h"

#include <algorithm>

#include "cpu_lanes.h"
#include "normal_batch_avx2.h"
#include "rng.h"

namespace sidestep {

void batch_standard_normal(const std::uint64_t* keys, std::uint64_t counter, double* out,
                           std::size_t n) {
  std::size_t k = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx2()) {
    constexpr std::size_t kPiece = 256;  // streams per call: its list of draws to redo
    std::uint32_t redo[kPiece];
    while (n - k >= 4) {
      std::size_t redo_count = 0;
      const std::size_t did = avx2::standard_normal_rectangles(keys + k, counter, out + k,
                                                               std::min(kPiece, n - k), redo, redo_count);
      for (std::size_t r = 0; r < redo_count; ++r)  // the wedges and the tail: the scalar code
        out[k + redo[r]] = standard_normal(keys[k + redo[r]], counter);
      k += did;
    }
  }
#endif
  for (; k < n; ++k) out[k] = standard_normal(keys[k], counter);
}

}  // namespace sidestep
