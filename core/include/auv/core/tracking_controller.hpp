// SPDX-License-Identifier: Apache-2.0
// The five-channel trajectory-tracking controller: per channel a LESO plus a feedback law
// (NTSM-ADRDC or the LADRC baseline), composed into thrust through the decoupling map.
//
// One control step, update(measurement, reference):
//   1. unwrap the measured heading;
//   2. each channel's LESO predicts with the virtual control actually applied over the last
//      period, then corrects with this sample's measurement;
//   3. each channel's law gives the virtual control U_i;
//   4. tau = B^-1(theta, psi) U with the measured attitude (pitch guarded);
//   5. every tau_i is checked finite; if one is not, the whole output is zero and flagged.
// The virtual control recorded for the next prediction is U; a caller that saturates or
// allocates thrust reports what was really applied with setAppliedThrust(), so the observers
// see the plant's real input and do not wind up.
#pragma once

#include <cstdint>
#include <new>
#include <type_traits>

#include "auv/core/control_laws.hpp"
#include "auv/core/decoupling.hpp"
#include "auv/core/heading.hpp"
#include "auv/core/leso.hpp"
#include "auv/core/pid_law.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/core/types.hpp"

namespace auv {

/// kNtsm: the paper's NTSM-ADRDC; kLadrc: the LADRC baseline; kPid: the PID cascade users fly
/// otherwise (ArduSub's), with the observer as its state estimator (pid_law.hpp).
enum class LawKind : std::uint8_t { kNtsm = 0, kLadrc = 1, kPid = 2 };

template <class T>
struct ControllerConfig {
  LawKind law;
  /// Control period h, s (> 0), as a precise coefficient (Q3.28 for fixed point: the observer
  /// gains at h = 1 ms need more than Q16.16's 66 LSB of h).
  typename Math<T>::Coef period_s;
  T observer_bw_rad_s;    ///< LESO bandwidth w0, rad/s (> 0), same for all channels
  NtsmGains<T> ntsm[kNumChannels];
  LadrcGains<T> ladrc[kNumChannels];
  PidGains<T> pid[kNumChannels];
  VehicleInertia<T> inertia;
  T pitch_limit_rad;      ///< decoupling guard, in (0, pi/2)
};

/// One navigation sample: position (m, north-east-down), pitch (rad), heading (rad, wrapped
/// to (-pi, pi] as a compass gives it; an unwrapped heading is accepted too).
template <class T>
struct Measurement {
  T x_m, y_m, z_m, theta_rad, psi_rad;
};

enum StatusFlag : std::uint8_t {
  kStatusPitchGuarded = 1u << 0,  ///< |theta| beyond the decoupling guard; clamped
  kStatusNonFinite = 1u << 1,     ///< a non-finite value reached the output; output zeroed
};

template <class T>
struct ControlOutput {
  Vec5<T> tau;        ///< thrust [N N N N m N m]
  Vec5<T> u_virtual;  ///< virtual control U (channel accelerations)
  std::uint8_t status;
};

template <class T>
class TrackingController {
 public:
  explicit TrackingController(const ControllerConfig<T>& cfg)
      : law_(cfg.law),
        observer_bw_rad_s_(cfg.observer_bw_rad_s),
        pitch_limit_rad_(cfg.pitch_limit_rad),
        inertia_(cfg.inertia),
        inv_inertia_(inverseOf(cfg.inertia)),
        gains_(lesoGainsZoh(cfg.observer_bw_rad_s, cfg.period_s)) {
    buildLaws(cfg);
    reset();
  }

  /// The same as assigning TrackingController(cfg), built in place: no copy of the whole
  /// controller passes through the stack. Every state is forgotten (reset()).
  void reconfigure(const ControllerConfig<T>& cfg) {
    law_ = cfg.law;
    observer_bw_rad_s_ = cfg.observer_bw_rad_s;
    pitch_limit_rad_ = cfg.pitch_limit_rad;
    inertia_ = cfg.inertia;
    inv_inertia_ = inverseOf(cfg.inertia);
    gains_ = lesoGainsZoh(cfg.observer_bw_rad_s, cfg.period_s);
    buildLaws(cfg);
    reset();
  }

  /// Forget all state. The next update() initialises every observer from its measurement
  /// (z = [y, 0, 0]) and assumes zero applied control, so a restart gives no thrust kick from
  /// stale estimates.
  void reset() {
    for (auto& l : leso_) l.reset();
    observers_ready_ = false;
    heading_.reset();
    u_applied_.setZero();
    attitude_ = makeAttitude(T(0), T(0), pitch_limit_rad_);
    sliding_.setZero();
    if (law_ == LawKind::kPid) {
      for (auto& p : laws_.pid) p.reset();
    }
  }

  /// A measurement with a non-finite field is rejected before it reaches any state: the
  /// output is zero with kStatusNonFinite, the observers and the heading keep their state (and
  /// are told that zero control was applied), and the next good sample continues from there.
  ControlOutput<T> update(const Measurement<T>& m, const ReferenceSample<T>& ref) {
    return step(m, ref, 1U, false);
  }

  /// As update(), for a sample `periods` periods after the last one (a lost sample, or an
  /// outage bridged by coast()): the observers predict across the whole gap with the control
  /// applied over it, then correct. periods == 1 is update(); 0 corrects only.
  ControlOutput<T> update(const Measurement<T>& m, const ReferenceSample<T>& ref,
                          std::uint32_t periods) {
    return step(m, ref, periods, false);
  }

  /// As update(m, ref, periods), writing the output into out (no copy of it through the stack:
  /// the control task's step keeps its output where it reports it).
  void updateInto(const Measurement<T>& m, const ReferenceSample<T>& ref, std::uint32_t periods,
                  ControlOutput<T>& out) {
    stepInto(m, ref, periods, false, out);
  }

  /// Advances the observers by `periods` periods of prediction with the control applied now
  /// held (no measurement): for the part of an outage during which the thrusters kept the last
  /// command. Report the control applied after it with setAppliedThrust().
  void coast(std::uint32_t periods) {
    for (std::size_t i = 0; i < kNumChannels; ++i) leso_[i].predict(gains_, u_applied_(Eigen::Index(i)), periods);
  }

  /// After an outage too long to bridge: each observer restarts from its measurement with the
  /// reference's rate and keeps its disturbance estimate, so the law's output follows from the
  /// tracking error alone (no kick from a rate estimate of zero on a moving vehicle, none from
  /// a disturbance estimate dropped to zero). The heading branch is kept.
  ControlOutput<T> resume(const Measurement<T>& m, const ReferenceSample<T>& ref) {
    return step(m, ref, 0U, true);
  }

  /// As resume(), writing the output into out.
  void resumeInto(const Measurement<T>& m, const ReferenceSample<T>& ref, ControlOutput<T>& out) {
    stepInto(m, ref, 0U, true, out);
  }

 private:
  ControlOutput<T> step(const Measurement<T>& m, const ReferenceSample<T>& ref, std::uint32_t periods,
                        bool restart) {
    ControlOutput<T> out;
    stepInto(m, ref, periods, restart, out);
    return out;
  }

  void stepInto(const Measurement<T>& m, const ReferenceSample<T>& ref, std::uint32_t periods, bool restart,
                ControlOutput<T>& out) {
    if constexpr (std::is_floating_point_v<T>) {
      stepBody(m, ref, periods, restart, out);
    } else {
      stepFlattened(m, ref, periods, restart, out);
    }
  }

  // Flattened in fixed point: GCC for the M3 kept the Q16.16 law out of line, five calls a step
  // with their saves and reloads (115 instructions a step). Not in floating point: the M4F's
  // float step is inlined already, and on a soft-float core the flattened step's frame more
  // than doubles (the M3 float image's step stack 472 -> 1000 B).
  [[gnu::flatten]] void stepFlattened(const Measurement<T>& m, const ReferenceSample<T>& ref,
                                      std::uint32_t periods, bool restart, ControlOutput<T>& out) {
    stepBody(m, ref, periods, restart, out);
  }

  void stepBody(const Measurement<T>& m, const ReferenceSample<T>& ref, std::uint32_t periods, bool restart,
                ControlOutput<T>& out) {
    const T measured[5] = {m.x_m, m.y_m, m.z_m, m.theta_rad, m.psi_rad};
    if (!allFinite(measured, 5)) {
      out.tau.setZero();
      out.u_virtual.setZero();
      out.status = kStatusNonFinite;
      u_applied_.setZero();
      return;
    }
    const T psi = heading_.update(m.psi_rad, ref.r(kChPsi));
    const T y[kNumChannels] = {m.x_m, m.y_m, m.z_m, m.theta_rad, psi};
    out.status = 0;
    // One loop per stage, each with its branch outside: the restart test and the law's
    // dispatch once a step, not once a channel. The observers' and the NTSM laws' loops are
    // unrolled: no loop counter, and each channel's loads scheduled with the others' (the
    // firmware step -71 instructions on the M4F and -138 on the M3, for 7 and 16 KB of flash).
    // The other laws' loops are the baselines', not the vehicle's step.
    if (restart) {
      for (std::size_t i = 0; i < kNumChannels; ++i) leso_[i].resumeAt(y[i], ref.rd(Eigen::Index(i)));
    } else {
      // A local copy of the shared gains: the observers' stores cannot alias it, so it stays
      // in registers across the five channels instead of being reloaded for each.
      const LesoGains<T> g = gains_;
      // In fixed point the common step, one period on with every observer running, is tested
      // once instead of once an observer (the M3 step -39 instructions). Not in floating point,
      // where the second loop cost the M4F's step frame 48 B (32 -> 80) for 3 instructions.
      if (!std::is_floating_point_v<T> && periods == 1U && observers_ready_) {
#pragma GCC unroll 5
        for (std::size_t i = 0; i < kNumChannels; ++i) leso_[i].updateInitialised(g, y[i], u_applied_(Eigen::Index(i)));
      } else {
#pragma GCC unroll 5
        for (std::size_t i = 0; i < kNumChannels; ++i) leso_[i].update(g, y[i], u_applied_(Eigen::Index(i)), periods);
      }
    }
    if constexpr (!std::is_floating_point_v<T>) observers_ready_ = true;  // every path initialises all five
    switch (law_) {
      case LawKind::kNtsm:
        {
          // The gains' validity tested once (buildLaws(), setLawGains()): a flag in a register
          // instead of each law's own test, a load, a compare and a branch a channel. (Two copies
          // of the stage, one for each case, cost the flattened fixed-point step more on the
          // M3; one out of line, its frame on the step's static stack.)
          const bool all_valid = ntsm_valid_;
#pragma GCC unroll 5
          for (std::size_t i = 0; i < kNumChannels; ++i) {
            const auto k = Eigen::Index(i);
            if (all_valid || laws_.ntsm[i].ok()) {
              out.u_virtual(k) = laws_.ntsm[i].updateValid(estimate(i), ref.channel(i), sliding_(k));
            } else {
              out.u_virtual(k) = T(0);
              sliding_(k) = T(0);
            }
          }
        }
        break;
      case LawKind::kLadrc:
        for (std::size_t i = 0; i < kNumChannels; ++i) {
          out.u_virtual(Eigen::Index(i)) = laws_.ladrc[i].update(estimate(i), ref.channel(i));
        }
        break;
      case LawKind::kPid:
        for (std::size_t i = 0; i < kNumChannels; ++i) {
          const auto k = Eigen::Index(i);
          out.u_virtual(k) = laws_.pid[i].update(estimate(i), ref.channel(i), u_applied_(k));
        }
        break;
      default: out.u_virtual.setZero(); break;
    }
    attitude_ = makeAttitude(m.theta_rad, m.psi_rad, pitch_limit_rad_);
    if (attitude_.pitch_guarded) out.status |= kStatusPitchGuarded;
    out.tau = thrustFromVirtual(out.u_virtual, attitude_, inertia_);
    // tau's test covers U's: U_x, U_y and U_z enter tau(0), U_theta tau(3) and U_psi tau(4),
    // each through a product with a finite factor, which is infinite or NaN for a non-finite
    // entry (never finite), and a sum with a non-finite term is non-finite. So tau is finite
    // only where U is.
    if (!allFinite(out.tau.data(), kNumChannels)) {
      out.tau.setZero();
      out.u_virtual.setZero();
      out.status |= kStatusNonFinite;
    }
    u_applied_ = out.u_virtual;
  }

 public:

  /// Reports the thrust actually applied after this step's update() (after saturation or
  /// allocation). The observers' next prediction uses B(theta, psi) tau_applied, with the
  /// attitude of the last update().
  void setAppliedThrust(const Vec5<T>& tau_applied) {
    u_applied_ = virtualFromThrust(tau_applied, attitude_, inv_inertia_);
  }

  /// New NTSM and LADRC gains from cfg (its ntsm and ladrc fields only), in force from the
  /// next update(): those of the law in force are taken (the controller holds one law family;
  /// its owner keeps the whole configuration). The laws are stateless, so nothing else changes:
  /// the observers, the heading branch and the applied control carry on (a gain change scales
  /// a term of U, no transient of the estimates). Gains out of their ranges are the caller's to
  /// refuse (parameters.hpp). Under PID nothing changes.
  void setLawGains(const ControllerConfig<T>& cfg) {
    for (std::size_t i = 0; i < kNumChannels; ++i) {
      if (law_ == LawKind::kNtsm) laws_.ntsm[i] = NtsmLaw<T>(cfg.ntsm[i]);
      if (law_ == LawKind::kLadrc) laws_.ladrc[i] = LadrcLaw<T>(cfg.ladrc[i]);
    }
    ntsm_valid_ = ntsmLawsValid();
  }

  /// The observer state of a channel (0..4) and the gains all five share.
  const LesoState<T>& observer(std::size_t channel) const { return leso_[channel]; }
  const LesoGains<T>& observerGains() const { return gains_; }
  /// What the controller was built with (the parts of its ControllerConfig it keeps; the whole
  /// configuration is its owner's, e.g. the control task's TaskStore).
  LawKind law() const { return law_; }
  T observerBandwidth() const { return observer_bw_rad_s_; }
  /// The gains of a channel's law; all zero when another law is in force.
  NtsmGains<T> ntsmGains(std::size_t channel) const {
    return law_ == LawKind::kNtsm ? laws_.ntsm[channel].gains() : NtsmGains<T>{};
  }
  LadrcGains<T> ladrcGains(std::size_t channel) const {
    return law_ == LawKind::kLadrc ? laws_.ladrc[channel].gains() : LadrcGains<T>{};
  }
  const Vec5<T>& appliedVirtualControl() const { return u_applied_; }
  /// The NTSM law's sliding variable s of each channel at the last update() or resume() (m or
  /// rad); 0 before the first, and always 0 under LADRC, which has none (hasSlidingVariable()).
  const Vec5<T>& slidingVariables() const { return sliding_; }
  bool hasSlidingVariable() const { return law_ == LawKind::kNtsm; }

 private:
  LawKind law_;
  bool ntsm_valid_ = false;      ///< law_ is kNtsm and all five laws' gains are valid
  /// Fixed point: every observer initialised (a step since reset()). Always equal to
  /// leso_[0].initialised(), since the five are initialised, resumed and reset together; kept
  /// as a member all the same, because reading the observer's flag cost the M3 step 8
  /// instructions (docs/timing.md).
  bool observers_ready_ = false;
  T observer_bw_rad_s_;
  T pitch_limit_rad_;
  VehicleInertia<T> inertia_;
  InverseInertia<T> inv_inertia_;  ///< for setAppliedThrust(): products, not divisions
  LesoGains<T> gains_;
  LesoState<T> leso_[kNumChannels];  ///< the five observers, which share gains_
  // One law family at a time, the one law_ names (the others would be dead weight in every
  // channel): built in place by buildLaws(); all three are trivially copyable and
  // destructible, so the union needs no more than its constructor.
  union Laws {
    Laws() : none{} {}
    std::uint8_t none;  ///< no law (an unknown LawKind: U = 0)
    NtsmLaw<T> ntsm[kNumChannels];
    LadrcLaw<T> ladrc[kNumChannels];
    PidLaw<T> pid[kNumChannels];
  } laws_;
  static_assert(std::is_trivially_copyable_v<NtsmLaw<T>> && std::is_trivially_copyable_v<LadrcLaw<T>> &&
                    std::is_trivially_copyable_v<PidLaw<T>>,
                "the law union is copied bytewise");

  /// Builds the laws of cfg.law (law_ must already be cfg.law) in laws_.
  void buildLaws(const ControllerConfig<T>& cfg) {
    for (std::size_t i = 0; i < kNumChannels; ++i) {
      switch (law_) {
        case LawKind::kNtsm: new (&laws_.ntsm[i]) NtsmLaw<T>(cfg.ntsm[i]); break;
        case LawKind::kLadrc: new (&laws_.ladrc[i]) LadrcLaw<T>(cfg.ladrc[i]); break;
        case LawKind::kPid: new (&laws_.pid[i]) PidLaw<T>(cfg.pid[i], cfg.period_s); break;
        default: break;
      }
    }
    ntsm_valid_ = ntsmLawsValid();
  }
  bool ntsmLawsValid() const {
    if (law_ != LawKind::kNtsm) return false;
    for (const NtsmLaw<T>& l : laws_.ntsm) {
      if (!l.ok()) return false;
    }
    return true;
  }
  ChannelEstimate<T> estimate(std::size_t i) const {
    return ChannelEstimate<T>{leso_[i].z1(), leso_[i].z2(), leso_[i].z3()};
  }
  HeadingUnwrapper<T> heading_;
  Vec5<T> u_applied_;
  Vec5<T> sliding_ = Vec5<T>::Zero();
  Attitude<T> attitude_{};
};

}  // namespace auv
