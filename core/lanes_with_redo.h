#pragma once
// The loop around a four-lane kernel that leaves some lanes to the scalar code: the
// kernel runs over pieces of at most kPiece elements, listing the lanes it could not
// finish (in increasing order), and each listed element is then redone one at a time.
// Used by stage 5's turn (core/flight.cpp) and the noise (core/normal_batch.cpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace sidestep {

// lanes(begin, count, redo, redo_count) does elements [begin, begin + d) for some d <= count
// (a multiple of four, at least four), appends to redo[0, ...) the offsets from begin of
// those it left, and returns d; redo_one(i) finishes element i. Returns how many elements
// from the front are done: all but the last n mod 4 or fewer.
template <class Lanes, class RedoOne>
std::size_t lanes_with_redo(std::size_t n, const Lanes& lanes, const RedoOne& redo_one) {
  constexpr std::size_t kPiece = 256;  // elements per kernel call: room for its redo list
  std::uint32_t redo[kPiece];
  std::size_t done = 0;
  while (n - done >= 4) {
    std::size_t redo_count = 0;
    const std::size_t did = lanes(done, std::min(kPiece, n - done), redo, redo_count);
    for (std::size_t r = 0; r < redo_count; ++r) redo_one(done + redo[r]);
    done += did;
  }
  return done;
}

}  // namespace sidestep
