// SPDX-License-Identifier: Apache-2.0
// The freshness rules of navigation samples, in one place: which complete sample the controller
// may act on, on which reference step, and when a navigation node counts as restarted.
//
// Time base. The controller's own clock (now_us from its caller; in lockstep the sample's
// time) is counted in control periods h from the first sample acted on (the epoch):
//   clock step  kc(now) = round((now - t_epoch) / h).
// A sample index never sets the reference time; it only says how many periods a sample lies
// after the last one acted on (its index step s). The reference step of a sample acted on is
// min(s, kc(now)): the sample's own instant, never ahead of the controller's clock, whatever the
// sender's clock does.
//
// Rules (N = timeout_periods, L = max_latency_periods, K = restart_confirm_samples):
//   1. The first complete sample after start is acted on at step 0 (the epoch).
//   2. Afterwards a sample with index i is consistent if its step s = s_last + (i - i_last)
//      (index difference modulo 2^16, 1..32767) lies at most one period ahead of the clock:
//      s <= kc(now) + 1. While the link is healthy the assembler takes frames of consistent
//      indices only (indexWindow()); everything else is Stale and leaves no trace.
//   3. A consistent sample with latency kc(now) - s > L is Late: dropped, counted, flagged.
//      Otherwise it is Fresh: acted on at step s. A sample one period ahead (s = kc + 1) moves
//      the epoch one period back (the sender's clock is ahead), at most once per kDriftSamples
//      samples acted on; after kDriftSamples fresh samples in a row that were all at least one
//      period late the epoch moves one period on (the sender's clock is behind). So clock drift
//      below 1 % is absorbed; a sudden latency is not, and stays Late, and a burst of samples
//      cannot walk the reference ahead of the clock (the next one is outside the window).
//   4. A navigation node that really restarted is recognised only after the sensor timeout
//      (N periods without a fresh sample): K complete samples in a row that are not
//      consistent with the old epoch, with indices increasing by exactly 1 and each in a later
//      clock period than the one before. The last of them is acted on at step kc(now): the
//      reference continues with the controller's clock. One replayed sample, a source stuck on
//      one index and a burst of garbage never qualify.
//   5. Failsafe zero command sets are numbered as the sample the navigation is at on the
//      controller's clock (strictly after the last set sent); the first real set after a
//      recovery answers its sample, or carries the next index where a zero set already used that
//      one (a recovery sample up to L periods late), so a receiver following the protocol never
//      drops the real commands after a recovery. L <= N - 2 keeps that case to the first set.
//   6. The E2E alive-counter step accepted is N + L, at most 14: the first sample after N - 1
//      lost ones, by a sender that was L periods late before, is in sequence. Beyond the timeout
//      the sequences restart (SensorSampleAssembler::resetSequences), so the E2E tolerance and
//      the timeout agree; the index, not the 4-bit counter, guards against replays. (With
//      N + L > 14 the first sample after 14 or more lost ones may be Skipped; the one after it
//      resynchronises.)
//
// validate() checks that a configuration obeys these relations. No heap, no clock of its own,
// O(1) per call.
#pragma once

#include <cstdint>

namespace auv::app {

struct FreshnessConfig {
  std::uint32_t period_us = 50000;            ///< control period h, > 0
  std::uint16_t timeout_periods = 3;          ///< N: failsafe after N periods without a sample
  std::uint16_t max_latency_periods = 1;      ///< L: 0 .. N - 2
  std::uint16_t restart_confirm_samples = 3;  ///< K: 2 .. 16
  /// Outages up to this many periods are bridged by the observers' prediction; a longer one
  /// restarts the observers from the measurement and the reference rate (see ControlTask).
  std::uint16_t coast_max_periods = 20;
};

enum class FreshnessError : std::uint8_t {
  kOk,
  kPeriod,         ///< period_us == 0
  kTimeout,        ///< timeout_periods < 2 (no lost sample could be ridden out)
  kLatency,        ///< max_latency_periods > timeout_periods - 2
  kRestartConfirm  ///< restart_confirm_samples outside 2..16
};

[[nodiscard]] constexpr FreshnessError validate(const FreshnessConfig& c) {
  if (c.period_us == 0U) return FreshnessError::kPeriod;
  if (c.timeout_periods < 2U) return FreshnessError::kTimeout;
  if (c.max_latency_periods + 2U > c.timeout_periods) return FreshnessError::kLatency;
  if (c.restart_confirm_samples < 2U || c.restart_confirm_samples > 16U) {
    return FreshnessError::kRestartConfirm;
  }
  return FreshnessError::kOk;
}

/// The E2E alive-counter step that agrees with the timeout (rule 6).
[[nodiscard]] constexpr std::uint8_t maxCounterStep(const FreshnessConfig& c) {
  const unsigned s = static_cast<unsigned>(c.timeout_periods) + c.max_latency_periods;
  return static_cast<std::uint8_t>(s > 14U ? 14U : (s < 1U ? 1U : s));
}

enum class SampleVerdict : std::uint8_t {
  kFresh,           ///< act on it at step()
  kLate,            ///< consistent but older than the latency bound: dropped
  kStale,           ///< older than, equal to or inconsistent with the last sample: dropped
  kRestartPending,  ///< inconsistent, during an outage: one more sample towards a restart
  kRestarted        ///< the K-th sample of a restarted sender: act on it at step()
};

/// (The small fields first: 20 bytes with no padding, on the step's stack.)
struct SampleDecision {
  SampleVerdict verdict = SampleVerdict::kStale;
  bool first = false;                 ///< the first sample since start (kFresh)
  std::uint16_t latency_periods = 0;  ///< kc(now) - step, saturating (kFresh, kLate)
  std::uint32_t step = 0;             ///< index step: last acted on + index difference
  std::uint32_t ref_step = 0;         ///< reference step, min(step, kc(now)) (kFresh, kRestarted)
  std::uint32_t gap_periods = 0;      ///< steps since the last sample acted on (kFresh; 0 first)
  std::uint32_t clock_step = 0;       ///< kc(now) at the classification (accept() reads it)
};

class SampleFreshness {
 public:
  /// Consecutive late-by-one fresh samples after which the epoch moves one period on.
  static constexpr std::uint16_t kDriftSamples = 100;

  explicit SampleFreshness(const FreshnessConfig& c) : c_(c) {}

  /// Forget everything: the next complete sample is the first one.
  void reset() { *this = SampleFreshness(c_); }

  /// New rules from the next call on, the state kept (a parameter change between two steps;
  /// c must pass validate()).
  void reconfigure(const FreshnessConfig& c) { c_ = c; }
  const FreshnessConfig& config() const { return c_; }

  bool synced() const { return synced_; }
  std::uint32_t lastStep() const { return last_step_; }
  std::uint16_t lastIndex() const { return last_index_; }
  std::uint64_t lastActedUs() const { return last_acted_us_; }

  /// Clock step kc(now) (0 before the first sample).
  std::uint32_t clockStep(std::uint64_t now_us) const {
    if (!synced_ || now_us <= epoch_us_) return epoch_step_;
    return epoch_step_ + periodsIn(now_us - epoch_us_ + c_.period_us / 2U);
  }

  /// Whole periods since the last sample acted on.
  std::uint32_t periodsSinceLast(std::uint64_t now_us) const {
    return now_us <= last_acted_us_ ? 0U : periodsIn(now_us - last_acted_us_);
  }

  /// True once N periods have passed without a fresh sample (the sensor timeout).
  bool timedOut(std::uint64_t now_us) const {
    return synced_ && periodsSinceLast(now_us) >= c_.timeout_periods;
  }

  /// The indices a frame may carry to be assembled at all (rule 2), while the link is healthy:
  /// base = the last index acted on, max_ahead = the steps the clock allows. False when any
  /// index must be assembled: before the first sample and during an outage (rule 4).
  bool indexWindow(std::uint64_t now_us, std::uint16_t& base, std::uint16_t& max_ahead) const {
    return indexWindow(read(now_us), base, max_ahead);
  }

  /// The clock at one instant: what indexWindow() and classify() read of it. Each figure is a
  /// division; a caller that makes both calls for one frame reads the clock once. A reading is
  /// valid until the next accept(), reset() or reconfigure(); after one, read again.
  struct ClockReading {
    std::uint32_t clock_step = 0;  ///< clockStep(now_us)
    bool timed_out = false;        ///< timedOut(now_us)
  };
  ClockReading read(std::uint64_t now_us) const {
    return ClockReading{clockStep(now_us), timedOut(now_us)};
  }

  /// indexWindow() at a reading of the clock.
  bool indexWindow(const ClockReading& at, std::uint16_t& base, std::uint16_t& max_ahead) const {
    if (!synced_ || at.timed_out) return false;
    base = last_index_;
    max_ahead = static_cast<std::uint16_t>(aheadAllowedAt(at.clock_step));
    return true;
  }

  /// Classifies a complete sample. Changes only the restart-candidate state; call accept() to
  /// act on a kFresh or kRestarted sample.
  SampleDecision classify(std::uint16_t index, std::uint64_t now_us) {
    return classify(index, read(now_us));
  }

  /// classify() at a reading of the clock.
  SampleDecision classify(std::uint16_t index, const ClockReading& at) {
    SampleDecision d;
    if (!synced_) {
      d.verdict = SampleVerdict::kFresh;
      d.first = true;
      return d;
    }
    const std::uint32_t kc = at.clock_step;
    d.clock_step = kc;
    const auto ahead = static_cast<std::uint16_t>(index - last_index_);
    if (ahead != 0U && ahead <= aheadAllowedAt(kc)) {
      d.step = last_step_ + ahead;
      d.ref_step = d.step < kc ? d.step : kc;
      d.gap_periods = ahead;
      const std::uint32_t lat = kc > d.step ? kc - d.step : 0U;
      d.latency_periods = static_cast<std::uint16_t>(lat > 0xFFFFU ? 0xFFFFU : lat);
      d.verdict = lat > c_.max_latency_periods ? SampleVerdict::kLate : SampleVerdict::kFresh;
      return d;
    }
    if (!at.timed_out) return d;  // kStale
    if (have_candidate_ && index == static_cast<std::uint16_t>(candidate_index_ + 1U) &&
        kc > candidate_step_) {
      ++candidates_;
    } else {
      candidates_ = 1;
    }
    have_candidate_ = true;
    candidate_index_ = index;
    candidate_step_ = kc;
    if (candidates_ < c_.restart_confirm_samples) {
      d.verdict = SampleVerdict::kRestartPending;
      return d;
    }
    d.verdict = SampleVerdict::kRestarted;
    d.step = kc;
    d.ref_step = kc;
    d.gap_periods = kc - last_step_;
    return d;
  }

  /// Records that the sample classified as d (kFresh or kRestarted) was acted on. now_us is
  /// the instant d was classified at (classify()'s now_us): d carries the clock step read then,
  /// so the clock is not read twice for one sample.
  void accept(std::uint16_t index, const SampleDecision& d, std::uint64_t now_us) {
    if (d.first) {
      synced_ = true;
      epoch_us_ = now_us;
      epoch_step_ = 0;
    } else if (d.verdict == SampleVerdict::kFresh) {
      const std::uint32_t kc = d.clock_step;
      if (since_rebase_ < kDriftSamples) ++since_rebase_;
      if (d.step > kc) {
        if (since_rebase_ >= kDriftSamples) {
          ++epoch_step_;  // the sender is ahead of our clock (rule 3): the epoch one period back
          since_rebase_ = 0;
        }
        late_run_ = 0;
      } else if (d.latency_periods >= 1U) {
        if (++late_run_ >= kDriftSamples) {
          // The sender is behind our clock (rule 3): the epoch one period on.
          if (epoch_step_ > 0U) {
            --epoch_step_;
          } else {
            epoch_us_ += c_.period_us;
          }
          late_run_ = 0;
        }
      } else {
        late_run_ = 0;
      }
    } else {
      late_run_ = 0;
    }
    last_index_ = index;
    last_step_ = d.step;
    last_acted_us_ = now_us;
    have_candidate_ = false;
    candidates_ = 0;
  }

 private:
  /// floor(dt_us / period), the same as the 64-bit quotient. Below 2^32 us (71 minutes) it is
  /// one 32-bit division, which the Cortex-M3/M4 do in hardware, instead of the library's
  /// 64-bit one (a few hundred instructions per step over the calls of a step).
  std::uint32_t periodsIn(std::uint64_t dt_us) const {
    if (dt_us <= 0xFFFFFFFFU) return static_cast<std::uint32_t>(dt_us) / c_.period_us;
    return static_cast<std::uint32_t>(dt_us / c_.period_us);
  }

  /// Largest index step a consistent sample may have at clock step kc (rule 2), at most 32767.
  std::uint32_t aheadAllowedAt(std::uint32_t kc) const {
    const std::uint32_t next = kc + 1U;
    if (next <= last_step_) return 0U;
    const std::uint32_t limit = next - last_step_;
    return limit > 32767U ? 32767U : limit;
  }

  FreshnessConfig c_;
  bool synced_ = false;
  std::uint64_t epoch_us_ = 0;
  std::uint32_t epoch_step_ = 0;
  std::uint16_t last_index_ = 0;
  std::uint32_t last_step_ = 0;
  std::uint64_t last_acted_us_ = 0;
  std::uint16_t late_run_ = 0;
  std::uint16_t since_rebase_ = kDriftSamples;  ///< samples acted on since the epoch moved back
  bool have_candidate_ = false;
  std::uint16_t candidate_index_ = 0;
  std::uint32_t candidate_step_ = 0;
  std::uint16_t candidates_ = 0;
};

}  // namespace auv::app
