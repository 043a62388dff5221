// SPDX-License-Identifier: Apache-2.0
// auv-bench: instruction counts of the control step on the target, for the QEMU TCG plugin
// (tools/run-qemu.sh --insn-count): every measured interval is bracketed by
// auv_bench_mark_begin()/auv_bench_mark_end(), and the image prints which intervals belong to
// which case:
//   series <name> <first> <stride> <count>
// names intervals first, first + stride, ... (count of them), in the order the plugin reports
// them. tests/target/bench_report.py turns the plugin's list and these lines into a table.
//
// Cases (step.*: ControlTask::onFrame of the frame that completes a sample, i.e. decode, the
// control step, allocation, quantisation and the ThrCmd frames pushed into the bus's transmit
// FIFO, as into a CAN controller's mailboxes; tick.*: ControlTask::onTick):
//   step.sequence       the recorded disturbed case (recorded.hpp), 2001 samples; the first is
//                       the initialising step after start (observers from the measurement,
//                       edot = 0 exactly in the pitch channel)
//   step.pitch_guard    |theta| = 1.5 rad beyond the 80 deg guard
//   step.heading_wrap_* the heading crossing -pi/+pi in both directions (the unwrapper's
//                       d > pi and d < -pi branches)
//   step.saturation     a 10 km position jump: allocator saturation (scale < 1)
//   step.extreme_*      every field at its raw maximum / minimum
//   tick.failsafe_*     the sensor timeout (entry) and the zero commands in failsafe
//   step.reinit         the first sample after failsafe at sample index 65535 with the heading
//                       at -pi: an index jump during the outage, so a restart candidate
//                       (freshness.hpp), dropped without a step
//   step.after_reinit   the sample after it (index wraps to 0): the second of the three
//                       candidates a restart needs, dropped too. The first sample's heading
//                       branch search is part.heading_first.
// and per component over the recorded case (the same pieces TrackingController::update runs):
//   part.reference      HelixTrajectory::sampleStep (sin, cos)
//   part.observer       heading unwrap + the five LESO updates
//   part.law            the five NTSM laws (signedPow twice, tanh once per channel)
//   part.decoupling     makeAttitude (sin, cos twice) + tau = B^-1 U
//   part.allocation     ThrustAllocator::allocate
//   part.heading_first  the first sample's heading branch search (HeadingUnwrapper's first
//                       update) for hints from the measurement's own branch to beyond the
//                       +-1000 rad clamp: constant time
//   tc.update           TrackingController::update alone (reference precomputed)
//   tc.nonfinite        update() with a NaN measurement (float only; not reachable from the
//                       bus, whose fields are integers)
//   bus.transfer        the in-memory bus carrying one step's three ThrCmd frames to the plant
//                       (replay.hpp): the wire's work, which the step cases leave out
//   empty               an empty interval: the markers' own cost, included in every count
// Exit 0 when every step produced its command set.
//
// Scalar: float by default, Q16.16 with AUV_SELFTEST_FIXED; newlib's float functions instead of
// portable_math.hpp with AUV_FLOAT_MATH_LIBM (the same in every translation unit).
#include <cstddef>
#include <cstdint>
#include <limits>

#include "auv/core/paper_params.hpp"
#include "auv/hal/board.hpp"
#include "auv/hal/cycle_counter.hpp"
#include "auv/selftest/recorded.hpp"
#include "auv/selftest/replay.hpp"
#include "auv/selftest/report.hpp"

#if defined(AUV_SELFTEST_FIXED)
#include "auv/core/fixed.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#endif

namespace auv::selftest {

#if defined(AUV_SELFTEST_FIXED)
using Scalar = Q16_16;
constexpr const char* kScalarName = "q16.16";
#elif defined(AUV_FLOAT_MATH_LIBM)
using Scalar = float;
constexpr const char* kScalarName = "float-libm";
#else
using Scalar = float;
constexpr const char* kScalarName = "float";
#endif

namespace {

std::uint32_t g_intervals = 0;

struct Mark {
  void begin() const noexcept { auv_bench_mark_begin(); }
  void end() const noexcept {
    auv_bench_mark_end();
    ++g_intervals;
  }
};

void series(const char* name, std::uint32_t first, std::uint32_t stride, std::uint32_t count) {
  Line().str("series ").str(name).sp().dec(first).sp().dec(stride).sp().dec(count).end();
}

Replay<Scalar> g_replay;
std::uint16_t g_index = 0;
std::uint64_t g_now_us = 0;
bool g_ok = true;

/// One sample through the task as series `name`: the step's marks bracket its completing
/// frame, the wire's the bus's transfer of what the task sent (Replay::step).
template <class StepMark = Mark, class WireMark = NoMark>
void measuredStep(const char* name, proto::NavSampleRaw s, const StepMark& step = StepMark{},
                  const WireMark& wire = WireMark{}) {
  s.sample_index = g_index;
  proto::ThrusterCommandRaw cmd;
  const std::uint32_t first = g_intervals;
  if (!g_replay.step(s, g_now_us, cmd, step, wire)) {
    Line().str("bench: FAILED: no command set in ").str(name).end();
    g_ok = false;
  }
  series(name, first, 1, g_intervals - first);
  ++g_index;
  g_now_us += Replay<Scalar>::kPeriodUs;
}

void measuredTick(const char* name) {
  proto::ThrusterCommandRaw cmd;
  const std::uint32_t first = g_intervals;
  (void)g_replay.tick(g_now_us, cmd, Mark{});
  series(name, first, 1, g_intervals - first);
  g_now_us += Replay<Scalar>::kPeriodUs;
}

proto::NavSampleRaw lastRecorded() { return recordedSample(kRecordedNavCount - 1); }

void taskCases() {
  proto::ThrusterCommandRaw cmd;
  const std::uint32_t first = g_intervals;
  for (std::size_t k = 0; k < kRecordedNavCount; ++k) {
    g_index = static_cast<std::uint16_t>(k);
    g_now_us = static_cast<std::uint64_t>(k) * Replay<Scalar>::kPeriodUs;
    if (!g_replay.step(recordedSample(k), g_now_us, cmd, Mark{})) g_ok = false;
  }
  series("step.sequence", first, 1, g_intervals - first);
  ++g_index;
  g_now_us += Replay<Scalar>::kPeriodUs;

  proto::NavSampleRaw s = lastRecorded();
  s.theta = 15000;
  measuredStep("step.pitch_guard", s);
  s = lastRecorded();
  s.psi = 31400;
  measuredStep("step.heading_wrap_prepare", s);
  s.psi = -31400;
  measuredStep("step.heading_wrap_down", s);
  s.psi = 31400;
  measuredStep("step.heading_wrap_up", s);
  s = lastRecorded();
  s.x = s.x + 100000000;  // +10 km
  measuredStep("step.saturation", s);
  measuredStep("step.saturation", s);
  s = lastRecorded();
  measuredStep("step.recover", s);
  measuredStep("bus.transfer", lastRecorded(), NoMark{}, Mark{});
  s.x = proto::kPositionRawMax;
  s.y = proto::kPositionRawMax;
  s.z = proto::kDepthRawMax;
  s.theta = proto::kPitchRawMax;
  s.psi = proto::kHeadingRawMax;
  measuredStep("step.extreme_max", s);
  s.x = -proto::kPositionRawMax;
  s.y = -proto::kPositionRawMax;
  s.z = proto::kDepthRawMin;
  s.theta = static_cast<std::int16_t>(-proto::kPitchRawMax);
  s.psi = static_cast<std::int16_t>(-proto::kHeadingRawMax + 1);
  measuredStep("step.extreme_min", s);

  // No sample for the timeout: the ticks in between are not measured, the one that enters
  // failsafe and the next one (zero commands) are.
  const std::uint16_t timeout = app::AppDefaults::kSensorTimeoutPeriods;
  for (std::uint16_t i = 1; i < timeout; ++i) {
    (void)g_replay.tick(g_now_us, cmd);
    g_now_us += Replay<Scalar>::kPeriodUs;
  }
  measuredTick("tick.failsafe_entry");
  measuredTick("tick.failsafe_zero");
  if (g_replay.task().mode() != proto::Mode::Failsafe) {
    Line().str("bench: FAILED: no failsafe after the sensor timeout").end();
    g_ok = false;
  }
  g_index = 65535;
  s = lastRecorded();
  s.psi = static_cast<std::int16_t>(-proto::kHeadingRawMax + 1);
  measuredStep("step.reinit", s);
  s = lastRecorded();
  measuredStep("step.after_reinit", s);
}

/// The pieces of TrackingController::update, over the recorded case, each measured.
void componentCases() {
  using T = Scalar;
  using Io = app::ScalarIo<T>;
  const app::TaskConfig<T>& tcfg = g_replay.config();
  const ControllerConfig<T>& cfg = tcfg.controller;
  static HelixTrajectory<T> traj(tcfg.reference, tcfg.reference_period_s);
  static ThrustAllocator<T, kNumThrusters> alloc;
  if (alloc.configure(tcfg.thrusters) != AllocStatus::kOk) g_ok = false;
  const LesoGains<T> gains = lesoGainsZoh(cfg.observer_bw_rad_s, cfg.period_s);
  static Leso<T> leso[kNumChannels] = {Leso<T>(gains), Leso<T>(gains), Leso<T>(gains),
                                       Leso<T>(gains), Leso<T>(gains)};
  static const NtsmLaw<T> law[kNumChannels] = {NtsmLaw<T>(cfg.ntsm[0]), NtsmLaw<T>(cfg.ntsm[1]),
                                               NtsmLaw<T>(cfg.ntsm[2]), NtsmLaw<T>(cfg.ntsm[3]),
                                               NtsmLaw<T>(cfg.ntsm[4])};
  static HeadingUnwrapper<T> heading;
  static TrackingController<T> ctl(cfg);
  const InverseInertia<T> inv_inertia = inverseOf(cfg.inertia);
  Vec5<T> u_applied = Vec5<T>::Zero();
  const Mark mark;
  const std::uint32_t first = g_intervals;
  for (std::size_t k = 0; k < kRecordedNavCount; ++k) {
    const proto::NavSampleRaw s = recordedSample(k);
    const Measurement<T> m{Io::fromTenThousandths(s.x), Io::fromTenThousandths(s.y),
                           Io::fromTenThousandths(s.z), Io::fromTenThousandths(s.theta),
                           Io::fromTenThousandths(s.psi)};
    mark.begin();
    const ReferenceSample<T> ref = traj.sampleStep(static_cast<std::int32_t>(k));
    mark.end();

    mark.begin();
    const T psi = heading.update(m.psi_rad, ref.r(kChPsi));
    const T y[kNumChannels] = {m.x_m, m.y_m, m.z_m, m.theta_rad, psi};
    for (std::size_t i = 0; i < kNumChannels; ++i) leso[i].update(y[i], u_applied(Eigen::Index(i)));
    mark.end();

    Vec5<T> u;
    mark.begin();
    for (std::size_t i = 0; i < kNumChannels; ++i) {
      const ChannelEstimate<T> z{leso[i].z1(), leso[i].z2(), leso[i].z3()};
      u(Eigen::Index(i)) = law[i].update(z, ref.channel(i));
    }
    mark.end();

    mark.begin();
    const Attitude<T> att = makeAttitude(m.theta_rad, m.psi_rad, cfg.pitch_limit_rad);
    const Vec5<T> tau = thrustFromVirtual(u, att, cfg.inertia);
    mark.end();

    mark.begin();
    const auto a = alloc.allocate(tau);
    mark.end();
    u_applied = virtualFromThrust(a.tau_applied, att, inv_inertia);

    mark.begin();
    const ControlOutput<T> out = ctl.update(m, ref);
    mark.end();
    ctl.setAppliedThrust(alloc.allocate(out.tau).tau_applied);
  }
  const std::uint32_t n = static_cast<std::uint32_t>(kRecordedNavCount);
  series("part.reference", first, 6, n);
  series("part.observer", first + 1, 6, n);
  series("part.law", first + 2, 6, n);
  series("part.decoupling", first + 3, 6, n);
  series("part.allocation", first + 4, 6, n);
  series("tc.update", first + 5, 6, n);

  // The first sample's branch search: the same cost for a hint on the measurement, at the
  // helix's largest reference heading (98 rad), at the clamp (+-1000 rad) and beyond it.
  {
    static constexpr T kHints[] = {sc<T>(0.0),    sc<T>(98.0),    sc<T>(-98.0),
                                   sc<T>(1000.0), sc<T>(-1000.0), sc<T>(5000.0)};
    const std::uint32_t at = g_intervals;
    for (const T near : kHints) {
      HeadingUnwrapper<T> unwrapper;
      mark.begin();
      const T psi = unwrapper.update(sc<T>(-3.1), near);
      mark.end();
      if (!(Math<T>::abs(psi - Math<T>::clamp(near, sc<T>(-1000.0), sc<T>(1000.0))) <= sc<T>(3.2))) g_ok = false;
    }
    series("part.heading_first", at, 1, static_cast<std::uint32_t>(sizeof(kHints) / sizeof(kHints[0])));
  }

  if constexpr (std::numeric_limits<T>::has_quiet_NaN) {
    const ReferenceSample<T> ref = traj.sampleStep(0);
    const Measurement<T> bad{std::numeric_limits<T>::quiet_NaN(), T(0), T(0), T(0), T(0)};
    const std::uint32_t at = g_intervals;
    mark.begin();
    const ControlOutput<T> out = ctl.update(bad, ref);
    mark.end();
    if ((out.status & kStatusNonFinite) == 0) g_ok = false;
    series("tc.nonfinite", at, 1, 1);
  }
}

int run() {
  // The SysTick interrupt (every 2^24 instructions) would land inside some interval; the bench
  // needs no clock. SYST_CSR is architectural on every ARMv7-M core.
  *reinterpret_cast<volatile std::uint32_t*>(static_cast<std::uintptr_t>(0xE000E010u)) = 0u;
  Line().str("auv-bench: scalar=").str(kScalarName).str(" board=").str(hal::boardName()).end();
  Line().str("info: sizeof TrackingController=")
      .dec(static_cast<std::uint32_t>(sizeof(TrackingController<Scalar>)))
      .str(" ControlTask=").dec(static_cast<std::uint32_t>(sizeof(app::ControlTask<Scalar>)))
      .str(" TaskStore=").dec(static_cast<std::uint32_t>(sizeof(app::TaskStore<Scalar>))).end();
  {
    const std::uint32_t at = g_intervals;
    const Mark mark;
    mark.begin();
    mark.end();
    series("empty", at, 1, 1);
  }
  if (!g_replay.start()) {
    Line().str("auv-bench: FAILED: the task refused its configuration").end();
    return 1;
  }
  taskCases();
  componentCases();
  Line().str("info: stack used ").dec(hal::boardStackUsedBytes()).str(" of ")
      .dec(hal::boardStackSizeBytes()).str(" bytes").end();
  Line().str("intervals ").dec(g_intervals).end();
  Line().str(g_ok ? "auv-bench: OK" : "auv-bench: FAILED").end();
  return g_ok ? 0 : 1;
}

}  // namespace
}  // namespace auv::selftest

int main() {
  auv::hal::boardInit();
  return auv::selftest::run();
}
