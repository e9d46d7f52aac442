#include "trace.h"

namespace sidestep::python {

namespace {
template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}
}  // namespace

void TraceRecorder::observe(const State& before, const StepOutput& step) {
  if (!wants(before.step)) return;
  const Commands& c = step.commands;
  trace_.t.push_back(before.time);
  append(trace_.x, before.x), append(trace_.y, before.y), append(trace_.heading, before.heading);
  append(trace_.desired, c.desired), append(trace_.nominal, c.nominal), append(trace_.safe, c.safe);
  append(trace_.opinion, c.opinion), append(trace_.attention, c.attention);
  for (const Mode m : c.mode) trace_.mode.push_back(static_cast<std::uint8_t>(m));
}

}  // namespace sidestep::python
