// SPDX-License-Identifier: Apache-2.0
// ControlTask's control step (control_task.hpp, which includes this file at its end; include
// that one): the sample taken, the reference, the controller, the allocation and the
// quantisation, in three out-of-line parts whose frames are never on the stack together
// (docs/timing.md). The frames the step sends are control_task_send.hpp's.
#pragma once

#include "auv/app/control_task.hpp"

namespace auv::app {

template <class T>
inline void ControlTask<T>::runStep(const proto::NavSampleRaw& s, const SampleDecision& d,
                                    std::uint64_t now_us) {
  runStep(s, d, now_us, now_us);
}

template <class T>
inline void ControlTask<T>::runStep(const proto::NavSampleRaw& s, const SampleDecision& d,
                                    std::uint64_t now_us, std::uint64_t acted_us) {
  const proto::Mode before = mode_;
  controlStep(s, d, before, acted_us);
  actuateStep(s, d, before);
  sendCommands(last_.commands, now_us);
  if (mode_ != before) sendStatus(now_us);
}

template <class T>
void ControlTask<T>::controlStep(const proto::NavSampleRaw& s, const SampleDecision& d,
                                 proto::Mode before, std::uint64_t acted_us) {
  using Io = ScalarIo<T>;
  fresh_.accept(s.sample_index, d, acted_us);
  if (d.verdict == SampleVerdict::kRestarted) saturatingAdd(health_.restarts, 1U);
  if (!d.first && d.gap_periods > 1U && before == proto::Mode::Running) {
    saturatingAdd(health_.lost_samples, d.gap_periods - 1U);
  }
  noteLatency(d.latency_periods);
  const Measurement<T> m{Io::fromTenThousandths(s.x), Io::fromTenThousandths(s.y),
                         Io::fromTenThousandths(s.z), Io::fromTenThousandths(s.theta),
                         Io::fromTenThousandths(s.psi)};
  // The step's results are written where lastStep() reports them, not copied there.
  if (sup_.state() == proto::ArmState::Hold) {
    last_.reference.r = hold_r_;  // at rest on the held point: no rate, no acceleration
    last_.reference.rd.setZero();
    last_.reference.rdd.setZero();
  } else {
    referenceAt(d.ref_step, last_.reference);
  }
  const ReferenceSample<T>& ref = last_.reference;
  ControlOutput<T>& out = last_.output;
  if (d.first) {
    ctl_.reset();
    ctl_.updateInto(m, ref, 1U, out);
  } else if (before == proto::Mode::Running) {
    ctl_.updateInto(m, ref, d.gap_periods, out);
  } else if (d.verdict == SampleVerdict::kRestarted || d.gap_periods > cfg_.coast_max_periods) {
    ctl_.resumeInto(m, ref, out);
  } else {
    // The observers were predicted up to failsafe entry (held_periods_) with the last
    // command; from there the thrusters had zero.
    const std::uint32_t rest = d.gap_periods > held_periods_ ? d.gap_periods - held_periods_ : 0U;
    ctl_.updateInto(m, ref, rest, out);
  }
  if (before != proto::Mode::Running) {
    faults_ &= static_cast<std::uint16_t>(~proto::fault::kSensorTimeout);
    mode_ = proto::Mode::Running;
  }
}

template <class T>
void ControlTask<T>::actuateStep(const proto::NavSampleRaw& s, const SampleDecision& d,
                                 proto::Mode before) {
  const ControlOutput<T>& out = last_.output;
  // tau_applied comes from the quantised commands below, not from the allocator's forces.
  typename Allocator::Result a;
  (void)thr_.allocate(out.tau, a);

  proto::ThrusterCommandRaw& cmd = last_.commands;
  // Every field is written below: quantise() the first kNumThrusters commands, this the rest.
  for (std::size_t i = kNumThrusters; i < proto::kMaxThrusters; ++i) cmd.cmd[i] = 0;
  // The sample it answers; right after a failsafe whose last zero set already carried that
  // index (a recovery sample up to max_latency_periods late), the next index, so that the set
  // supersedes the zero set at every receiver instead of being dropped as already completed;
  // the same for the first step after a re-arm (the disarmed zero sets went on numbering).
  cmd.sample_index = s.sample_index;
  if (before != proto::Mode::Running && (!d.first || steps_run_ > 0U) &&
      static_cast<std::int16_t>(static_cast<std::uint16_t>(s.sample_index - last_sent_index_)) <= 0) {
    cmd.sample_index = static_cast<std::uint16_t>(last_sent_index_ + 1U);
  }
  cmd.count = static_cast<std::uint8_t>(kNumThrusters);
  // In place (quantise() allows it): a.force_n becomes the forces the commands really give.
  const bool curve_clamped = thr_.quantise(a.force_n, cmd, a.force_n);
  thr_.producedInto(a.force_n, last_.tau_applied);
  if (cfg_.observe_applied_thrust) ctl_.setAppliedThrust(last_.tau_applied);

  std::uint16_t f = faults_ & static_cast<std::uint16_t>(
                                  ~(proto::fault::kDecouplingGuard | proto::fault::kOutputSaturated |
                                    proto::fault::kNonFiniteOutput));
  if (out.status & kStatusPitchGuarded) f |= proto::fault::kDecouplingGuard;
  if (out.status & kStatusNonFinite) f |= proto::fault::kNonFiniteOutput;
  if (a.scale < T(1) || curve_clamped) f |= proto::fault::kOutputSaturated;
  faults_ = f;

  last_raw_ = s;
  last_.sample_index = s.sample_index;
  last_.step = d.ref_step;
  last_.gap_periods = d.gap_periods;
  last_.latency_periods = d.latency_periods;
  ++steps_run_;
  last_sent_index_ = cmd.sample_index;
}

template <class T>
inline void ControlTask<T>::referenceAt(std::uint32_t step, ReferenceSample<T>& out) const {
  static_assert(std::is_trivially_destructible<ReferenceSample<T>>::value,
                "a sample is overwritten in place without its destructor");
  if (cfg_.require_mission) {
    ::new (&out) ReferenceSample<T>(mission_.reference(step));
  } else {
    ::new (&out) ReferenceSample<T>(traj_.sampleStep(static_cast<std::int32_t>(step)));
  }
}

}  // namespace auv::app
