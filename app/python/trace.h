#pragma once
// A run's trace in double precision: one row per recorded step, holding the state
// before the step and the commands decided from it, the rows of `sidestep run --csv`
// (read through the run's observer, core/run.h).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/state.h"
#include "core/step_output.h"

namespace sidestep::python {

struct Trace {
  std::size_t aircraft = 0;
  std::vector<double> t;  // s, one per row
  // Per row and aircraft, index row * aircraft + i.
  std::vector<double> x, y;                            // m
  std::vector<double> heading, desired, nominal, safe;  // rad
  std::vector<double> opinion;                         // z steering the nominal heading
  std::vector<double> attention;                       // 1/s
  std::vector<std::uint8_t> mode;                      // sidestep::Mode

  std::size_t rows() const { return t.size(); }
};

// Records every `every`-th step (steps 0, every, 2 every, ...).
class TraceRecorder {
 public:
  TraceRecorder(std::size_t aircraft, int every) : every_(every) { trace_.aircraft = aircraft; }
  void observe(const State& before, const StepOutput& step);
  bool wants(std::int64_t step) const { return step % every_ == 0; }  // a row of this step
  Trace& trace() { return trace_; }

 private:
  Trace trace_;
  int every_;
};

}  // namespace sidestep::python
