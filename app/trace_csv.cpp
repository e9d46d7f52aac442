#include "trace_csv.h"

#include <charconv>

namespace sidestep::app {

namespace {
// Shortest round-trip text, so a rerun is byte-identical and nothing is rounded away.
void put(std::ostream& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, r.ptr - buf);
}
}  // namespace

void write_trace_header(std::ostream& out) {
  out << "t,id,x,y,heading,desired,nominal,safe,opinion,attention,mode\n";
}

void write_trace_rows(std::ostream& out, const State& st, const Commands& c) {
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    put(out, st.time), out << ',' << i << ',';
    for (double v : {st.x[i], st.y[i], st.heading[i], c.desired[i], c.nominal[i], c.safe[i],
                     c.opinion[i], c.attention[i]})
      put(out, v), out << ',';
    out << mode_name(c.mode[i]) << '\n';
  }
}

}  // namespace sidestep::app
