// SPDX-License-Identifier: Apache-2.0
// The supported ranges of the controller's tunable gains, sized for Q16.16, in one place: the
// parameter service's ranges (firmware/app/include/auv/app/parameters.hpp, every scalar) and the
// scenario files' checks for --scalar fixed (sim_host/include/auv/sim/scenario_limits.hpp) both
// take them from here. A gain outside its range is refused there with an error; nothing here is
// checked at run time.
#pragma once

namespace auv::tuning {

/// NTSM beta, J, sigma: at least 65 Q16.16 LSB (1.5 % resolution), at most 1000 (a 1000 1/s
/// reaching law at 20 Hz is already far beyond anything stable; NtsmGains::valid()'s own bound,
/// 4096, is the exact sums' limit above it).
inline constexpr double kNtsmGainMin = 1e-3;
inline constexpr double kNtsmGainMax = 1000.0;

/// Observer bandwidth w0 and LADRC bandwidth wc, rad/s: Q16.16 holds kp = wc^2 and the
/// observer's l3 ~ 0.21 w0^2 and its states up to 100 rad/s; above pi / h (63 rad/s at 20 Hz) no
/// sampled design makes sense anyway.
inline constexpr double kBandwidthMaxRadS = 100.0;

}  // namespace auv::tuning
