// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/metrics.hpp"

#include <algorithm>
#include <limits>

namespace auv::sim {

Metrics computeMetrics(const std::vector<double>& t_s, const std::vector<double>& e_m,
                       double window_start_s, double converge_threshold_m) {
  Metrics m;
  m.window_start_s = window_start_s;
  double mx = -std::numeric_limits<double>::infinity();
  double mn = std::numeric_limits<double>::infinity();
  double sum = 0;
  const std::size_t n = std::min(t_s.size(), e_m.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (t_s[i] < window_start_s) continue;
    mx = std::max(mx, e_m[i]);
    mn = std::min(mn, e_m[i]);
    sum += e_m[i];
    ++m.samples_in_window;
  }
  if (m.samples_in_window > 0) {
    m.max_m = mx;
    m.min_m = mn;
    m.avg_m = sum / m.samples_in_window;
  }
  m.converge_s = -1;
  for (std::size_t i = n; i-- > 0;) {
    if (!(e_m[i] < converge_threshold_m)) break;
    m.converge_s = t_s[i];
  }
  return m;
}

}  // namespace auv::sim
