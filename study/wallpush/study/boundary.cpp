// wallpush/study/boundary.cpp: the bisection of one boundary line.
#include "wallpush/study/boundary.hpp"

namespace wallpush::study::detail {

LineResult bisect(const SweepSpec& s, std::size_t line, const std::vector<double>& values, const Evaluate& eval) {
  const auto& B = s.boundary;
  const Axis& ax = s.axes[B.axis];
  LineResult L;
  L.values = values;
  int it = 0;
  const auto at = [&](double v, std::string* limit) {
    Point p;
    p.values = values;
    p.values[B.axis] = v;
    p.boundary = true;
    p.line = line;
    p.iteration = it;
    p.index = boundary_point_index(s, line, it);
    ++it;
    const PointStats st = eval(p, nullptr);
    if (limit) *limit = st.limit();
    return metric_value(st, B.metric);
  };
  double a = ax.lo, b = ax.hi;
  std::string lim_a, lim_b;
  const double ma = at(a, &lim_a), mb = at(b, &lim_b);
  L.m_lo = ma, L.m_hi = mb;
  const bool sa = ma > B.threshold, sb = mb > B.threshold;
  if (sa == sb) {
    L.status = sa ? "above" : "below";
  } else {
    while (b - a > B.tolerance && it < 2 + B.iterations) {
      const double mid = 0.5 * (a + b);
      std::string lim;
      if ((at(mid, &lim) > B.threshold) == sa) a = mid, lim_a = lim;
      else b = mid, lim_b = lim;
    }
    L.value = 0.5 * (a + b);
    L.status = "found";
  }
  L.lo = a, L.hi = b;
  L.limit_lo = lim_a, L.limit_hi = lim_b;
  L.evaluations = it;
  return L;
}

}  // namespace wallpush::study::detail
