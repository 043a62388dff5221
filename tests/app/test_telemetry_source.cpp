// SPDX-License-Identifier: Apache-2.0
// telemetrySet(): after a step of the tracking controller, each channel's telemetry carries
// the step's reference, the observer's z1, z2, z3, the NTSM sliding variable and the applied
// virtual control, in the bus's LSBs, in double, float and Q16.16; LADRC has no sliding
// variable; values beyond a field saturate; the telemetry frames decode back to the same set.
#include <cmath>
#include <cstdint>

#include "auv/app/telemetry_source.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/core/paper_params.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv;

namespace {

template <class T>
ReferenceSample<T> reference() {
  ReferenceSample<T> r;
  const double v[5] = {5.0, 15.0, 2.5, 0.03, 0.4};
  for (Eigen::Index k = 0; k < 5; ++k) {
    r.r(k) = Math<T>::fromDouble(v[k]);
    r.rd(k) = Math<T>::fromDouble(0.1 * double(k));
    r.rdd(k) = T(0);
  }
  return r;
}

template <class T>
double d(T v) {
  return Math<T>::toDouble(v);
}

long wantRaw(double x, double scale, long max) {
  const double r = std::round(x * scale);
  return r > max ? max : (r < -max ? -max : long(r));
}

/// Runs a few steps from an offset pose and checks the set against the controller's state.
/// tol_lsb: rounding of x * scale in T (0 for double, 1 for float and Q16.16).
template <class T>
void checkAfterSteps(LawKind law, long tol_lsb) {
  TrackingController<T> c(paperControllerConfig<T>(law));
  const ReferenceSample<T> ref = reference<T>();
  Measurement<T> m{T(0), T(0), T(0), T(0), T(0)};
  for (int k = 0; k < 5; ++k) {
    (void)c.update(m, ref);
    m.x_m = m.x_m + Math<T>::fromDouble(0.01);
    m.psi_rad = m.psi_rad + Math<T>::fromDouble(0.002);
  }
  const proto::tlm::SetRaw s = app::telemetrySet(c, ref, 4321);
  LONGS_EQUAL(4321, s.sample_index);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto k = Eigen::Index(i);
    const LesoState<T>& o = c.observer(i);
    const proto::tlm::ChannelRaw& ch = s.ch[i];
    CHECK(std::labs(wantRaw(d(ref.r(k)), 1e4, 2147483647L) - ch.ref) <= tol_lsb);
    CHECK(std::labs(wantRaw(d(o.z1()), 1e4, 2147483647L) - ch.z1) <= tol_lsb);
    CHECK(std::labs(wantRaw(d(o.z2()), 1e3, 32767) - ch.z2) <= tol_lsb);
    CHECK(std::labs(wantRaw(d(o.z3()), 1e3, 32767) - ch.z3) <= tol_lsb);
    CHECK(std::labs(wantRaw(d(c.appliedVirtualControl()(k)), 1e3, 32767) - ch.u) <= tol_lsb);
    if (law == LawKind::kNtsm) {
      CHECK(std::labs(wantRaw(d(c.slidingVariables()(k)), 1e3, 32767) - ch.sigma) <= tol_lsb);
      // The NTSM sliding variable of a channel with an error is not zero: the value is real.
      CHECK(ch.sigma != 0 || i == 3);
    } else {
      LONGS_EQUAL(proto::tlm::kSigmaNone, ch.sigma);
    }
  }
}

}  // namespace

TEST_GROUP(TelemetrySource){};

TEST(TelemetrySource, CarriesTheControllersStateInDouble) {
  checkAfterSteps<double>(LawKind::kNtsm, 0);
  checkAfterSteps<double>(LawKind::kLadrc, 0);
}

TEST(TelemetrySource, CarriesTheControllersStateInFloat) {
  checkAfterSteps<float>(LawKind::kNtsm, 1);
  checkAfterSteps<float>(LawKind::kLadrc, 1);
}

TEST(TelemetrySource, CarriesTheControllersStateInFixed) {
  checkAfterSteps<Q16_16>(LawKind::kNtsm, 1);
  checkAfterSteps<Q16_16>(LawKind::kLadrc, 1);
}

TEST(TelemetrySource, TheSlidingVariableIsTheLawsOwn) {
  // s = e + |e'|^lambda sgn(e') / beta with e = z1 - r, e' = z2 - r' (docs/design.md section 4).
  TrackingController<double> c(paperControllerConfig<double>(LawKind::kNtsm));
  const ReferenceSample<double> ref = reference<double>();
  (void)c.update(Measurement<double>{1.0, 2.0, 3.0, 0.1, 0.2}, ref);
  (void)c.update(Measurement<double>{1.1, 2.0, 3.0, 0.1, 0.2}, ref);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto k = Eigen::Index(i);
    const double e = c.observer(i).z1() - ref.r(k);
    const double ed = c.observer(i).z2() - ref.rd(k);
    const double s = e + std::copysign(std::pow(std::fabs(ed), c.ntsmGains(i).lambda), ed) / c.ntsmGains(i).beta;
    DOUBLES_EQUAL(s, c.slidingVariables()(k), 1e-9 * (1.0 + std::fabs(s)));
  }
}

TEST(TelemetrySource, FixedValuesBeyondQ16MultipliedByTheScaleStillConvert) {
  // 3000 m * 10^4 does not fit Q16.16; the conversion must scale in 64 bits.
  using Io = app::ScalarIo<Q16_16>;
  LONGS_EQUAL(30000000, Io::scaledRound(Q16_16(3000), 10000, -2147483647, 2147483647));
  LONGS_EQUAL(-30000000, Io::scaledRound(Q16_16(-3000), 10000, -2147483647, 2147483647));
  LONGS_EQUAL(32767, Io::scaledRound(Q16_16(40), 1000, -32767, 32767));
  LONGS_EQUAL(-32767, Io::scaledRound(Q16_16(-40), 1000, -32767, 32767));
  LONGS_EQUAL(1500, Io::scaledRound(Q16_16::fromDouble(1.5), 1000, -32767, 32767));
  using IoD = app::ScalarIo<double>;
  LONGS_EQUAL(32767, IoD::scaledRound(40.0, 1000, -32767, 32767));
  LONGS_EQUAL(0, IoD::scaledRound(std::nan(""), 1000, -32767, 32767));
  LONGS_EQUAL(-2, IoD::scaledRound(-0.0015, 1000, -32767, 32767));
}

TEST(TelemetrySource, TheFramesDecodeBackToTheSet) {
  TrackingController<float> c(paperControllerConfig<float>(LawKind::kNtsm));
  const ReferenceSample<float> ref = reference<float>();
  (void)c.update(Measurement<float>{0.f, 0.f, 0.f, 0.f, 0.f}, ref);
  const proto::tlm::SetRaw s = app::telemetrySet(c, ref, 9);
  proto::tlm::TelemetryEncoder enc;
  proto::tlm::TelemetryReceiver rx;
  CanFrame frames[proto::tlm::kFrameCount];
  enc.encode(s, frames);
  for (const CanFrame& f : frames) (void)rx.onFrame(f);
  LONGS_EQUAL(1, rx.completed());
  for (std::size_t i = 0; i < 5; ++i) {
    LONGS_EQUAL(s.ch[i].ref, rx.set().ch[i].ref);
    LONGS_EQUAL(s.ch[i].z3, rx.set().ch[i].z3);
    LONGS_EQUAL(s.ch[i].sigma, rx.set().ch[i].sigma);
  }
}

TEST(TelemetrySource, ResetForgetsTheSlidingVariables) {
  TrackingController<double> c(paperControllerConfig<double>(LawKind::kNtsm));
  const ReferenceSample<double> ref = reference<double>();
  (void)c.update(Measurement<double>{1.0, 2.0, 3.0, 0.1, 0.2}, ref);
  CHECK(c.slidingVariables().cwiseAbs().maxCoeff() > 0.0);
  c.reset();
  DOUBLES_EQUAL(0.0, c.slidingVariables().cwiseAbs().maxCoeff(), 0.0);
  const proto::tlm::SetRaw s = app::telemetrySet(c, ref, 0);
  for (const auto& ch : s.ch) LONGS_EQUAL(0, ch.sigma);
}
