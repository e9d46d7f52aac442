#include "live_values.h"

#include <cmath>

namespace sidestep::editor {

LiveValues live_values(const LiveRun& r, std::size_t i) {
  LiveValues v;
  const RunHistory& h = r.history;
  const Recording& rec = h.live;
  if (i >= rec.aircraft || rec.frames() == 0) return v;
  const std::size_t frame = shown_sample(r), k = rec.at(frame, i);
  v.valid = true;
  v.time = rec.time[frame];
  v.position = {rec.x[k], rec.y[k]};
  v.mode = rec.mode[k];
  v.opinion = rec.opinion[k];
  v.attention = k < h.attention.size() ? h.attention[k] : 0.0;
  v.heading = rec.heading[k], v.desired = rec.desired[k], v.nominal = rec.nominal[k], v.safe = rec.safe[k];
  for (std::size_t j = 0; j < rec.aircraft; ++j) {
    const std::size_t kj = rec.at(frame, j);
    if (j == i || rec.mode[kj] == Mode::arrived) continue;
    const double d = std::hypot(rec.x[kj] - rec.x[k], rec.y[kj] - rec.y[k]);
    if (v.nearest < 0 || d < v.nearest_distance) v.nearest = static_cast<int>(j), v.nearest_distance = d;
  }
  return v;
}

}  // namespace sidestep::editor
