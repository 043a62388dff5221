// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/fault_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "auv/core/e2e.hpp"

namespace auv::sim {
namespace {

std::string num(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return "null";  // JSON has no nan / inf
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", *v);
  return b;
}

std::string field(const char* key, const std::string& v) { return std::string(", \"") + key + "\": " + v; }

std::string statsJson(const FaultStats& s) {
  char b[200];
  std::snprintf(b, sizeof b,
                "{\"in\": %llu, \"out\": %llu, \"dropped\": %llu, \"altered\": %llu, \"added\": %llu, "
                "\"delayed\": %llu}",
                static_cast<unsigned long long>(s.frames_in), static_cast<unsigned long long>(s.frames_out),
                static_cast<unsigned long long>(s.dropped), static_cast<unsigned long long>(s.altered),
                static_cast<unsigned long long>(s.added), static_cast<unsigned long long>(s.delayed));
  return b;
}

}  // namespace

FaultMonitor::FaultMonitor(const FaultInjector& inj, std::uint64_t period_us)
    : inj_(inj), period_us_(period_us) {}

void FaultMonitor::onControllerFrame(long k, const CanFrame& f) {
  const std::uint64_t now_us = static_cast<std::uint64_t>(k) * period_us_;
  if (peak_.size() <= static_cast<std::size_t>(k)) peak_.resize(static_cast<std::size_t>(k) + 1, 0);
  if (inFaultDirection(FaultDirection::kCmd, f)) {
    // Each frame on its own (CRC only): an ESC drops a set under an index it has already
    // completed, but the controller did act on that sample, and that is what is measured.
    proto::Message m{};
    if (f.len != e2e::kProtectedLen || !proto::messageForId(f.id, m) ||
        e2e::frameCrc(proto::info(m).data_id, f) != f.data[0])
      return;
    const std::uint16_t index = le::loadU16(&f.data[6]);
    const int peak = std::max(std::abs(int{le::loadI16(&f.data[2])}), std::abs(int{le::loadI16(&f.data[4])}));
    peak_[static_cast<std::size_t>(k)] = std::max(peak_[static_cast<std::size_t>(k)], peak);
    const long lag = static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<std::uint16_t>(k & 0xFFFF) - index));
    max_answer_lag_ = std::max(max_answer_lag_, std::labs(lag));
    const auto& frozen = inj_.frozenIndices(FaultDirection::kNav);
    const auto it = frozen.find(index);
    if (peak != 0 && it != frozen.end() && it->second <= now_us && acted_period_ != k) {
      ++frozen_acted_on_;
      acted_period_ = k;
    }
    return;
  }
  if (status_rx_.push(f) != proto::FrameStatus::Accepted) return;
  proto::ControllerStatus st;
  if (status_rx_.popStatus(st)) {
    fault_bits_ |= st.faults;
    if (st.mode == proto::Mode::Failsafe && (!have_mode_ || mode_ != proto::Mode::Failsafe)) ++failsafe_entries_;
    if (have_mode_ && mode_ == proto::Mode::Failsafe && st.mode == proto::Mode::Running) recoveries_.push_back(k);
    if (st.mode == proto::Mode::Running && inj_.freezeActive(FaultDirection::kNav, now_us)) ++running_in_freeze_;
    mode_ = st.mode;
    have_mode_ = true;
  }
  proto::ErrorCounters e;
  if (status_rx_.popErrors(e)) {
    errors_ = e;
    have_errors_ = true;
  }
}

void FaultMonitor::onControllerStep(long k, std::uint32_t reference_step, std::uint32_t steps_run) {
  if (steps_run == steps_run_) return;  // no step in this period
  steps_run_ = steps_run;
  have_step_ = true;
  max_ref_shift_ = std::max(max_ref_shift_, std::labs(static_cast<long>(reference_step) - k));
}

void FaultMonitor::endPeriod(long k, bool fresh) {
  if (peak_.size() <= static_cast<std::size_t>(k)) peak_.resize(static_cast<std::size_t>(k) + 1, 0);
  if (!fresh) ++stale_periods_;
  if (have_mode_ && mode_ == proto::Mode::Failsafe) ++failsafe_periods_;
}

std::string FaultMonitor::jsonFields(const std::vector<SampleRow>& rows) const {
  // Figures that may not exist are optionals (no nan arithmetic: the tests trap FE_INVALID).
  using Opt = std::optional<double>;
  auto maxInto = [](Opt& m, double v) { m = m ? std::max(*m, v) : v; };
  const std::uint64_t start_us = inj_.firstStartUs();
  const long start_k = static_cast<long>(start_us / period_us_) + (start_us % period_us_ != 0 ? 1 : 0);
  const long n = static_cast<long>(peak_.size());

  Opt max_e;
  for (const SampleRow& r : rows)
    if (std::llround(r.t_s * 1e6) >= static_cast<long long>(start_us)) maxInto(max_e, r.e_m);
  const long steady_periods = std::lround(FaultMetricParams::kSteadyWindowS * 1e6 / static_cast<double>(period_us_));
  Opt steady;
  for (long k = std::max(0L, start_k - steady_periods); k < std::min(start_k, n); ++k) maxInto(steady, peak_[k]);
  // Recovery points: every Failsafe -> Running; without a failsafe, the end of the fault windows.
  std::vector<long> rec = recoveries_;
  if (failsafe_entries_ == 0 && inj_.lastEndUs() != ~0ULL) {
    const std::uint64_t e = inj_.lastEndUs();
    rec.push_back(static_cast<long>(e / period_us_) + (e % period_us_ != 0 ? 1 : 0));
  }
  rec.erase(std::remove_if(rec.begin(), rec.end(), [&](long r) { return r >= n; }), rec.end());  // after the run
  Opt rec_peak;
  for (long r : rec) {
    for (long k = r; k < std::min(n, r + FaultMetricParams::kRecoveryPeriods); ++k) maxInto(rec_peak, peak_[k]);
  }
  Opt ratio;
  if (steady.has_value() && rec_peak.has_value() && steady.value() > 0) ratio = rec_peak.value() / steady.value();
  const bool any_freeze = inj_.hasFreeze(FaultDirection::kNav);

  std::string s;
  s += field("fault_start_s", num(static_cast<double>(start_us) * 1e-6));
  s += field("max_e_after_fault_m", num(max_e));
  s += field("steady_peak_cmd_raw", num(steady));
  s += field("recovery_peak_cmd_raw", num(rec_peak));
  s += field("recovery_peak_ratio", num(ratio));
  s += field("recoveries", num(static_cast<double>(rec.size())));
  s += field("failsafe_entries", num(static_cast<double>(failsafe_entries_)));
  s += field("failsafe_periods", num(static_cast<double>(failsafe_periods_)));
  s += field("stale_command_periods", num(static_cast<double>(stale_periods_)));
  s += field("status_fault_bits", num(static_cast<double>(fault_bits_)));
  s += field("running_during_freeze", any_freeze ? num(running_in_freeze_ > 0 ? 1.0 : 0.0) : "null");
  s += field("frozen_acted_on", any_freeze ? num(static_cast<double>(frozen_acted_on_)) : "null");
  s += field("max_answer_lag_periods", num(static_cast<double>(max_answer_lag_)));
  s += field("max_ref_shift_periods", have_step_ ? num(static_cast<double>(max_ref_shift_)) : "null");
  if (have_errors_) {
    char b[160];
    std::snprintf(b, sizeof b,
                  "{\"crc\": %u, \"counter\": %u, \"length\": %u, \"range\": %u, \"mismatch\": %u, "
                  "\"incomplete\": %u}",
                  errors_.crc, errors_.counter, errors_.length, errors_.range, errors_.mismatch, errors_.incomplete);
    s += field("ctrl_errors", b);
  } else {
    s += field("ctrl_errors", "null");
  }
  s += field("fault_nav", statsJson(inj_.stats(FaultDirection::kNav)));
  s += field("fault_cmd", statsJson(inj_.stats(FaultDirection::kCmd)));
  return s;
}

}  // namespace auv::sim
