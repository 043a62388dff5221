// SPDX-License-Identifier: Apache-2.0
// Error metrics of docs/design.md section 6, over the samples at the control instants.
#pragma once

#include <vector>

namespace auv::sim {

struct Metrics {
  double window_start_s = 0;
  double max_m = 0, min_m = 0, avg_m = 0;  ///< of E over samples with t >= window_start_s
  /// Earliest sample time after which E stays below the threshold until the end of the run;
  /// negative if E ends above it (never converged).
  double converge_s = -1;
  int samples_in_window = 0;
  /// Max of E over every plant step (1 ms) in the window, between the control instants too.
  /// Filled by the simulator, not by computeMetrics().
  double max_fine_m = 0;
};

/// t_s and e_m are equally long, t_s increasing. A window that holds no sample gives
/// samples_in_window = 0 and max/min/avg = 0.
Metrics computeMetrics(const std::vector<double>& t_s, const std::vector<double>& e_m,
                       double window_start_s, double converge_threshold_m);

}  // namespace auv::sim
