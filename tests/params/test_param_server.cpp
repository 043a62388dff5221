// SPDX-License-Identifier: Apache-2.0
// The parameter table and server through their public API, in every scalar: the table's own
// consistency, get / set / list / commit / abort, every reason code, the range edges of every
// parameter, the armed rules, and a set of several gains staged mid-run and applied atomically.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "auv/app/param_server.hpp"
#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"

#include <CppUTest/TestHarness.h>

using auv::CanFrame;
namespace app = auv::app;
namespace proto = auv::proto;
using proto::ParamOp;
using proto::ParamReason;

/// CHECK_EQUAL prints the reason's number.
SimpleString StringFrom(proto::ParamReason r) { return StringFrom(static_cast<int>(r)); }

namespace {

std::uint32_t bitsOf(float f) { return proto::wireBits(f); }
float floatOf(std::uint32_t b) { return proto::wireFloat(b); }
/// The neighbouring binary32 values of a finite v, by their bits (std::nextafter raises
/// FE_UNDERFLOW next to 0, which the test harness reports).
float nextUp(float v) {
  const std::uint32_t b = bitsOf(v);
  if (v == 0.0F) return floatOf(1U);
  return floatOf(v > 0.0F ? b + 1U : b - 1U);
}
float nextDown(float v) {
  const std::uint32_t b = bitsOf(v);
  if (v == 0.0F) return floatOf(0x80000001U);
  return floatOf(v > 0.0F ? b - 1U : b + 1U);
}

/// A requester written against the codec, and the server with the task's configuration: what a
/// control task does with them (frame in, ack out; applyPending between steps).
template <class T>
struct Bench {
  app::TaskConfig<T> cfg = app::defaultTaskConfig<T>(auv::LawKind::kNtsm);
  app::ParamServer<T> server;
  proto::ParamRequestEncoder req;
  proto::ParamAckDecoder acks;
  bool armed = false;
  std::uint64_t now_us = 0;
  std::size_t n_acks = 0;

  /// Sends one request; true with the ack if one came back at once.
  bool send(ParamOp op, std::uint16_t key, std::uint32_t value, proto::ParamAck& out) {
    CanFrame f;
    req.encode({static_cast<std::uint8_t>(op), key, value}, f);
    return deliver(f, out);
  }
  bool deliver(const CanFrame& f, proto::ParamAck& out) {
    CanFrame a;
    if (!server.onFrame(f, cfg, armed, now_us, a)) return false;
    return decode(a, out);
  }
  bool decode(const CanFrame& a, proto::ParamAck& out) {
    ++n_acks;
    return acks.push(a, out) == proto::FrameStatus::Accepted;
  }
  proto::ParamAck ask(ParamOp op, std::uint16_t key, std::uint32_t value = 0) {
    proto::ParamAck a;
    CHECK_TRUE(send(op, key, value, a));
    return a;
  }
  ParamReason set(std::uint16_t id, float v) { return ask(ParamOp::Set, id, bitsOf(v)).reason; }
  /// Commit, then the control task's applyPending(); the ack of whichever answered.
  proto::ParamAck commit(std::uint16_t count, app::ParamApplyResult* result = nullptr) {
    proto::ParamAck a;
    if (send(ParamOp::Commit, count, 0, a)) return a;
    CanFrame f;
    const app::ParamApplyResult r = server.applyPending(cfg, armed, f);
    CHECK_TRUE(r.ack);
    if (result != nullptr) *result = r;
    CHECK_TRUE(decode(f, a));
    return a;
  }
  float get(std::uint16_t id) { return floatOf(ask(ParamOp::Get, id).value_bits); }
};

const app::ParamInfo& info(std::uint16_t id) { return app::kParams[app::paramIndex(id)]; }

constexpr std::uint16_t kBetaX = 0x0100U;
constexpr std::uint16_t kLambdaX = 0x0101U;
constexpr std::uint16_t kJx = 0x0102U;
constexpr std::uint16_t kSigmaPsi = 0x0143U;
constexpr std::uint16_t kLadrcZ = 0x0220U;
constexpr std::uint16_t kObserver = 0x0300U;
constexpr std::uint16_t kTimeout = 0x0400U;
constexpr std::uint16_t kLatency = 0x0401U;
constexpr std::uint16_t kThruster3 = 0x0503U;

}  // namespace

TEST_GROUP(ParamTable){};

TEST(ParamTable, IdsAndNamesAreUniqueAndFollowTheScheme) {
  for (std::size_t i = 0; i < app::kParamCount; ++i) {
    const app::ParamInfo& p = app::kParams[i];
    UNSIGNED_LONGS_EQUAL(i, app::paramIndex(p.id));
    for (std::size_t k = i + 1; k < app::kParamCount; ++k) {
      CHECK(p.id != app::kParams[k].id);
      CHECK(std::strcmp(p.name, app::kParams[k].name) != 0);
    }
    CHECK(p.min < p.max);
  }
  UNSIGNED_LONGS_EQUAL(app::kParamCount, app::paramIndex(0x0000U));
  UNSIGNED_LONGS_EQUAL(app::kParamCount, app::paramIndex(0x0104U));
  STRCMP_EQUAL("ntsm.psi.sigma", info(kSigmaPsi).name);
  STRCMP_EQUAL("thruster.3.full_scale_n", info(kThruster3).name);
  UNSIGNED_LONGS_EQUAL(36, app::kParamCount);
}

TEST(ParamTable, TheMappingReachesEveryFieldAndOnlyIt) {
  // Writing one parameter changes that parameter only (read back through every entry).
  for (std::size_t i = 0; i < app::kParamCount; ++i) {
    app::TaskConfig<double> c = app::defaultTaskConfig<double>(auv::LawKind::kNtsm);
    app::ParamValue<double> v = app::readParam(c, app::kParams[i]);
    v.real += 0.25;
    v.count = static_cast<std::uint16_t>(v.count + 1U);
    app::writeParam(c, app::kParams[i], v);
    for (std::size_t k = 0; k < app::kParamCount; ++k) {
      const auto now = app::readParam(c, app::kParams[k]);
      const auto def = app::defaultParam<double>(app::kParams[k]);
      const bool changed = now.real != def.real || now.count != def.count;
      CHECK_EQUAL(i == k, changed);
    }
  }
}

TEST(ParamTable, DefaultsAreTheNamedOnesAndInsideTheRangeInEveryScalar) {
  const auto paper = auv::paperControllerConfig<double>();
  DOUBLES_EQUAL(paper.ntsm[0].lambda, app::defaultParam<double>(info(kLambdaX)).real, 0.0);
  DOUBLES_EQUAL(paper.observer_bw_rad_s, app::defaultParam<double>(info(kObserver)).real, 0.0);
  DOUBLES_EQUAL(auv::OpenChoices::kLadrcBandwidthRadS, app::defaultParam<double>(info(kLadrcZ)).real, 0.0);
  DOUBLES_EQUAL(app::AppDefaults::kDefaultMaxForceN, app::defaultParam<double>(info(kThruster3)).real, 0.0);
  UNSIGNED_LONGS_EQUAL(app::AppDefaults::kSensorTimeoutPeriods, app::defaultParam<double>(info(kTimeout)).count);
  for (const app::ParamInfo& p : app::kParams) {
    proto::WireStatus st{};
    app::ParamValue<float> f;
    CHECK(ParamReason::Ok == app::paramFromWire(p, app::paramToWire(p, app::defaultParam<float>(p), st), f));
    app::ParamValue<auv::Q16_16> q;
    CHECK(ParamReason::Ok == app::paramFromWire(p, app::paramToWire(p, app::defaultParam<auv::Q16_16>(p), st), q));
    app::ParamValue<double> d;
    CHECK(ParamReason::Ok == app::paramFromWire(p, app::paramToWire(p, app::defaultParam<double>(p), st), d));
  }
}

TEST(ParamTable, ArmedRulesAreTheDocumentedOnes) {
  CHECK(app::ArmedRule::kBoundedStep == info(kBetaX).armed);
  CHECK(app::ArmedRule::kBoundedStep == info(kLambdaX).armed);
  CHECK(app::ArmedRule::kBoundedStep == info(kLadrcZ).armed);
  CHECK(app::ArmedRule::kRefused == info(kObserver).armed);
  CHECK(app::ArmedRule::kRefused == info(kThruster3).armed);
  CHECK(app::ArmedRule::kAllowed == info(kTimeout).armed);
  CHECK(app::param_change::kLaws == app::changeOf(info(kSigmaPsi)));
  CHECK(app::param_change::kObserver == app::changeOf(info(kObserver)));
  CHECK(app::param_change::kFreshness == app::changeOf(info(kLatency)));
  CHECK(app::param_change::kThrusters == app::changeOf(info(kThruster3)));
}

// ---------------------------------------------------------------------------------------------

template <class T>
void rangeEdgesOfEveryParameter(bool fixed) {
  for (const app::ParamInfo& p : app::kParams) {
    Bench<T> b;
    const float below = nextDown(p.min);
    const float above_min = nextUp(p.min);
    const float below_max = nextDown(p.max);
    const float above = nextUp(p.max);
    CHECK_EQUAL(p.min_open ? ParamReason::OutOfRange : ParamReason::Ok, b.set(p.id, p.min));
    CHECK(ParamReason::OutOfRange == b.set(p.id, below));
    CHECK_EQUAL(p.max_open ? ParamReason::OutOfRange : ParamReason::Ok, b.set(p.id, p.max));
    CHECK(ParamReason::OutOfRange == b.set(p.id, above));
    if (p.integer) {
      // The next binary32 after a small count is a fraction: not a count.
      CHECK(ParamReason::NotRepresentable == b.set(p.id, above_min));
      CHECK(ParamReason::NotRepresentable == b.set(p.id, below_max));
      CHECK(ParamReason::Ok == b.set(p.id, p.min + 1.0F));
    } else {
      // Just inside an open bound, Q16.16 rounds onto it (lambda 1 + 2^-23 is 1.0, a bandwidth of
      // 1.4e-45 is 0): refused as not representable; a closed bound or an IEEE scalar takes it.
      const bool onto_bound = fixed && p.min_open;
      CHECK_EQUAL(onto_bound ? ParamReason::NotRepresentable : ParamReason::Ok, b.set(p.id, above_min));
      const bool onto_max = fixed && p.max_open;
      CHECK_EQUAL_TEXT(onto_max ? ParamReason::NotRepresentable : ParamReason::Ok, b.set(p.id, below_max), p.name);
    }
    CHECK(ParamReason::OutOfRange == b.ask(ParamOp::Set, p.id, 0x7FC00000U).reason);  // NaN
    CHECK(ParamReason::OutOfRange == b.ask(ParamOp::Set, p.id, 0xFF800000U).reason);  // -inf
  }
}

TEST_GROUP(ParamServer){};

TEST(ParamServer, RangeEdgesOfEveryParameterDouble) { rangeEdgesOfEveryParameter<double>(false); }
TEST(ParamServer, RangeEdgesOfEveryParameterFloat) { rangeEdgesOfEveryParameter<float>(false); }
TEST(ParamServer, RangeEdgesOfEveryParameterFixed) { rangeEdgesOfEveryParameter<auv::Q16_16>(true); }

TEST(ParamServer, GetAndListReportTheValueInForce) {
  Bench<float> b;
  const proto::ParamAck g = b.ask(ParamOp::Get, kSigmaPsi);
  CHECK(ParamReason::Ok == g.reason);
  UNSIGNED_LONGS_EQUAL(kSigmaPsi, g.key);
  UNSIGNED_LONGS_EQUAL(bitsOf(b.cfg.controller.ntsm[4].sigma), g.value_bits);
  for (std::uint16_t i = 0; i < app::kParamCount; ++i) {
    const proto::ParamAck l = b.ask(ParamOp::List, i);
    CHECK(ParamReason::Ok == l.reason);
    UNSIGNED_LONGS_EQUAL(app::kParams[i].id, l.key);
    UNSIGNED_LONGS_EQUAL(b.ask(ParamOp::Get, l.key).value_bits, l.value_bits);
  }
  const proto::ParamAck end = b.ask(ParamOp::List, static_cast<std::uint16_t>(app::kParamCount));
  CHECK(ParamReason::UnknownId == end.reason);
  UNSIGNED_LONGS_EQUAL(app::kParamCount, end.key);
  // Any index past the end answers with the number of parameters, not the index asked.
  const proto::ParamAck far = b.ask(ParamOp::List, 0xFFFFU);
  CHECK(ParamReason::UnknownId == far.reason);
  UNSIGNED_LONGS_EQUAL(app::kParamCount, far.key);
  CHECK(ParamReason::UnknownId == b.ask(ParamOp::Get, 0x0104U).reason);
  CHECK(ParamReason::UnknownId == b.ask(ParamOp::Set, 0x0600U, bitsOf(1.0F)).reason);
  CHECK(ParamReason::BadRequest == b.ask(static_cast<ParamOp>(5), kBetaX).reason);
  CHECK(ParamReason::BadRequest == b.ask(static_cast<ParamOp>(15), kBetaX).reason);
  UNSIGNED_LONGS_EQUAL(b.n_acks, b.server.counters().requests);
}

TEST(ParamServer, DoubleValuesBinary32CannotCarryAreFlaggedInexact) {
  Bench<double> b;
  const proto::ParamAck g = b.ask(ParamOp::Get, kLambdaX);  // 15/13
  CHECK(ParamReason::OkInexact == g.reason);
  UNSIGNED_LONGS_EQUAL(bitsOf(static_cast<float>(15.0 / 13.0)), g.value_bits);
  CHECK(ParamReason::Ok == b.ask(ParamOp::Get, kObserver).reason);  // 15 is a binary32
  // A value set over the bus round-trips exactly.
  CHECK(ParamReason::Ok == b.set(kLambdaX, floatOf(g.value_bits)));
  CHECK(ParamReason::Ok == b.commit(1).reason);
  const proto::ParamAck again = b.ask(ParamOp::Get, kLambdaX);
  CHECK(ParamReason::Ok == again.reason);
  UNSIGNED_LONGS_EQUAL(g.value_bits, again.value_bits);
}

TEST(ParamServer, FixedPointAcksTheValueItWillHold) {
  Bench<auv::Q16_16> b;
  const proto::ParamAck a = b.ask(ParamOp::Set, kJx, bitsOf(0.6F));
  CHECK(ParamReason::Ok == a.reason);
  const auto held = auv::Q16_16::fromRaw(39322);  // round(0.6 * 65536)
  DOUBLES_EQUAL(held.toDouble(), static_cast<double>(floatOf(a.value_bits)), 0.0);
  CHECK(ParamReason::Ok == b.commit(1).reason);
  CHECK(held == b.cfg.controller.ntsm[0].j);
  UNSIGNED_LONGS_EQUAL(a.value_bits, b.ask(ParamOp::Get, kJx).value_bits);
  // Every default a Q16.16 controller holds travels exactly.
  for (std::uint16_t i = 0; i < app::kParamCount; ++i) {
    CHECK(ParamReason::Ok == b.ask(ParamOp::List, i).reason);
  }
}

TEST(ParamServer, CommitAppliesEverythingOnlyInApplyPending) {
  Bench<double> b;
  const app::TaskConfig<double> before = b.cfg;
  CHECK(ParamReason::Ok == b.set(kBetaX, 0.7F));
  CHECK(ParamReason::Ok == b.set(kTimeout, 5.0F));
  CHECK(ParamReason::Ok == b.set(kThruster3, 2000.0F));
  CHECK(ParamReason::Ok == b.set(kBetaX, 0.65F));  // replaces the first set of the same id
  UNSIGNED_LONGS_EQUAL(3, b.server.stagedCount());
  proto::ParamAck a;
  CHECK_FALSE(b.send(ParamOp::Commit, 3, 0, a));  // answered once in force
  CHECK_TRUE(b.server.commitPending());
  // Nothing written yet; while waiting, changes are Busy and reads are answered.
  DOUBLES_EQUAL(before.controller.ntsm[0].beta, b.cfg.controller.ntsm[0].beta, 0.0);
  CHECK(ParamReason::Busy == b.set(kJx, 0.7F));
  CHECK(ParamReason::Busy == b.ask(ParamOp::Commit, 3).reason);
  CHECK(ParamReason::Busy == b.ask(ParamOp::Abort, 0).reason);
  CHECK(proto::paramOk(b.ask(ParamOp::Get, kBetaX).reason));
  DOUBLES_EQUAL(0.6, static_cast<double>(b.get(kBetaX)), 1e-7);
  CanFrame f;
  const app::ParamApplyResult r = b.server.applyPending(b.cfg, false, f);
  CHECK_TRUE(r.ack);
  UNSIGNED_LONGS_EQUAL(3, r.applied);
  UNSIGNED_LONGS_EQUAL(app::param_change::kLaws | app::param_change::kFreshness | app::param_change::kThrusters,
                       r.changed);
  CHECK_TRUE(b.decode(f, a));
  CHECK(ParamReason::Ok == a.reason);
  UNSIGNED_LONGS_EQUAL(3, a.key);
  DOUBLES_EQUAL(static_cast<double>(0.65F), b.cfg.controller.ntsm[0].beta, 0.0);
  UNSIGNED_LONGS_EQUAL(5, b.cfg.sensor_timeout_periods);
  DOUBLES_EQUAL(2000.0, b.cfg.thrusters[3].max_force_n, 0.0);
  DOUBLES_EQUAL(before.thrusters[2].max_force_n, b.cfg.thrusters[2].max_force_n, 0.0);
  // Applied once: a second call has nothing to do.
  CHECK_FALSE(b.server.applyPending(b.cfg, false, f).ack);
  UNSIGNED_LONGS_EQUAL(0, b.server.stagedCount());
  UNSIGNED_LONGS_EQUAL(1, b.server.counters().commits);
}

TEST(ParamServer, CountMismatchAbortAndEmptyCommit) {
  Bench<float> b;
  const app::TaskConfig<float> before = b.cfg;
  CHECK(ParamReason::Ok == b.set(kBetaX, 0.7F));
  CHECK(ParamReason::Ok == b.set(kJx, 0.7F));
  const proto::ParamAck m = b.ask(ParamOp::Commit, 3);  // a Set was lost
  CHECK(ParamReason::CountMismatch == m.reason);
  UNSIGNED_LONGS_EQUAL(2, m.key);
  UNSIGNED_LONGS_EQUAL(0, b.server.stagedCount());  // discarded
  CHECK(before.controller.ntsm[0].beta == b.cfg.controller.ntsm[0].beta);
  CHECK(ParamReason::Ok == b.set(kBetaX, 0.7F));
  const proto::ParamAck ab = b.ask(ParamOp::Abort, 0);
  CHECK(ParamReason::Ok == ab.reason);
  UNSIGNED_LONGS_EQUAL(1, ab.key);
  const proto::ParamAck empty = b.ask(ParamOp::Commit, 0);
  CHECK(ParamReason::Ok == empty.reason);
  UNSIGNED_LONGS_EQUAL(0, empty.key);
  CHECK(before.controller.ntsm[0].beta == b.cfg.controller.ntsm[0].beta);
  CHECK_FALSE(b.server.commitPending());
  UNSIGNED_LONGS_EQUAL(1, b.server.counters().refused);
}

TEST(ParamServer, FreshnessRulesBetweenParametersAreChecked) {
  Bench<double> b;
  // L <= N - 2: latency 2 with the default timeout 3 is refused as a whole...
  CHECK(ParamReason::Ok == b.set(kLatency, 2.0F));
  CHECK(ParamReason::Ok == b.set(kBetaX, 0.7F));
  const proto::ParamAck a = b.commit(2);
  CHECK(ParamReason::Inconsistent == a.reason);
  UNSIGNED_LONGS_EQUAL(kLatency, a.key);
  DOUBLES_EQUAL(2.0, static_cast<double>(floatOf(a.value_bits)), 0.0);
  DOUBLES_EQUAL(0.6, b.cfg.controller.ntsm[0].beta, 0.0);  // nothing of the set applied
  // ...and taken together with a timeout of 4.
  CHECK(ParamReason::Ok == b.set(kLatency, 2.0F));
  CHECK(ParamReason::Ok == b.set(kTimeout, 4.0F));
  CHECK(ParamReason::Ok == b.commit(2).reason);
  UNSIGNED_LONGS_EQUAL(2, b.cfg.max_latency_periods);
  UNSIGNED_LONGS_EQUAL(4, b.cfg.sensor_timeout_periods);
  // Lowering the timeout under the latency bound alone is refused.
  CHECK(ParamReason::Ok == b.set(kTimeout, 3.0F));
  const proto::ParamAck c = b.commit(1);
  CHECK(ParamReason::Inconsistent == c.reason);
  UNSIGNED_LONGS_EQUAL(kTimeout, c.key);
}

TEST(ParamServer, ArmedRefusesWhatWouldKickTheVehicle) {
  Bench<double> b;
  b.armed = true;
  const proto::ParamAck obs = b.ask(ParamOp::Set, kObserver, bitsOf(20.0F));
  CHECK(ParamReason::RefusedArmed == obs.reason);
  DOUBLES_EQUAL(15.0, static_cast<double>(floatOf(obs.value_bits)), 0.0);  // still in force
  CHECK(ParamReason::RefusedArmed == b.set(kThruster3, 3000.0F));
  CHECK(ParamReason::Ok == b.set(kTimeout, 6.0F));
  CHECK(ParamReason::Ok == b.set(kLatency, 0.0F));
  // Gains: within 10 % of the value in force, not beyond.
  CHECK(ParamReason::Ok == b.set(kJx, 0.6F * 1.0999F));
  CHECK(ParamReason::Ok == b.set(kSigmaPsi, 0.55F * 0.901F));
  CHECK(ParamReason::ArmedStepTooLarge == b.set(kBetaX, 0.6F * 1.1001F));
  CHECK(ParamReason::ArmedStepTooLarge == b.set(kLadrcZ, 0.3F * 0.8F));
  CHECK(ParamReason::Ok == b.commit(4).reason);
  UNSIGNED_LONGS_EQUAL(6, b.cfg.sensor_timeout_periods);
  DOUBLES_EQUAL(0.6 * 1.0999, b.cfg.controller.ntsm[0].j, 1e-6);
  DOUBLES_EQUAL(15.0, b.cfg.controller.observer_bw_rad_s, 0.0);
  DOUBLES_EQUAL(4000.0, b.cfg.thrusters[3].max_force_n, 0.0);
  // Disarmed, the same changes are taken.
  b.armed = false;
  CHECK(ParamReason::Ok == b.set(kObserver, 20.0F));
  CHECK(ParamReason::Ok == b.set(kThruster3, 3000.0F));
  CHECK(ParamReason::Ok == b.set(kBetaX, 1.2F));
  CHECK(ParamReason::Ok == b.commit(3).reason);
  DOUBLES_EQUAL(20.0, b.cfg.controller.observer_bw_rad_s, 0.0);
}

TEST(ParamServer, ArmingBetweenCommitAndApplyRefusesTheWholeSet) {
  Bench<float> b;
  CHECK(ParamReason::Ok == b.set(kJx, 0.7F));
  CHECK(ParamReason::Ok == b.set(kObserver, 20.0F));
  proto::ParamAck a;
  CHECK_FALSE(b.send(ParamOp::Commit, 2, 0, a));
  const app::TaskConfig<float> before = b.cfg;
  CanFrame f;
  const app::ParamApplyResult r = b.server.applyPending(b.cfg, true, f);  // armed meanwhile
  CHECK_TRUE(r.ack);
  UNSIGNED_LONGS_EQUAL(0, r.changed);
  UNSIGNED_LONGS_EQUAL(0, r.applied);
  CHECK_TRUE(b.decode(f, a));
  // The gain step (0.6 -> 0.7, 17 %) comes first in the set.
  CHECK(ParamReason::ArmedStepTooLarge == a.reason);
  UNSIGNED_LONGS_EQUAL(kJx, a.key);
  CHECK(before.controller.ntsm[0].j == b.cfg.controller.ntsm[0].j);
  CHECK(before.controller.observer_bw_rad_s == b.cfg.controller.observer_bw_rad_s);
  UNSIGNED_LONGS_EQUAL(0, b.server.stagedCount());
}

TEST(ParamServer, SeveralGainsStagedMidRunApplyAtomically) {
  // A control loop: each period, the frames of that period arrive (one request at a time, in
  // between the steps and at any point of the period), then applyPending(), then the step,
  // which sees the whole configuration. The set changes J and sigma of all five channels and the
  // LADRC bandwidth of one; its frames are spread over six periods. Every step must see either
  // the old gains or the new ones, never a mix, and the new ones from the period of the commit.
  Bench<auv::Q16_16> b;
  using Q = auv::Q16_16;
  const app::TaskConfig<Q> old_cfg = b.cfg;
  const std::uint16_t ids[] = {0x0102, 0x0103, 0x0112, 0x0113, 0x0122, 0x0123,
                               0x0132, 0x0133, 0x0142, 0x0143, 0x0210};
  constexpr std::size_t kN = sizeof ids / sizeof ids[0];
  float values[kN];
  for (std::size_t i = 0; i < kN; ++i) {
    const float old_v = static_cast<float>(app::readParam(old_cfg, info(ids[i])).real.toDouble());
    values[i] = old_v * 1.05F;  // within the armed bound: the vehicle is armed throughout
  }
  b.armed = true;
  auto sameAs = [&](const app::TaskConfig<Q>& ref, const app::TaskConfig<Q>& c) {
    for (const app::ParamInfo& p : app::kParams) {
      const auto x = app::readParam(ref, p);
      const auto y = app::readParam(c, p);
      if (!(x.real == y.real) || x.count != y.count) return false;
    }
    return true;
  };
  app::TaskConfig<Q> new_cfg = old_cfg;
  for (std::size_t i = 0; i < kN; ++i) {
    app::ParamValue<Q> v;
    CHECK(ParamReason::Ok == app::paramFromWire(info(ids[i]), bitsOf(values[i]), v));
    app::writeParam(new_cfg, info(ids[i]), v);
  }
  std::size_t next = 0;
  std::size_t old_steps = 0;
  std::size_t new_steps = 0;
  bool committed = false;
  proto::WireStatus st{};
  for (int period = 0; period < 12; ++period) {
    b.now_us = static_cast<std::uint64_t>(period) * 50000U;
    // Two sets per period from period 1 on; the commit in period 7.
    for (int k = 0; k < 2 && period >= 1 && next < kN; ++k, ++next) {
      const proto::ParamAck a = b.ask(ParamOp::Set, ids[next], bitsOf(values[next]));
      CHECK(ParamReason::Ok == a.reason);
      // The ack carries the value as Q16.16 will hold it.
      UNSIGNED_LONGS_EQUAL(app::paramToWire(info(ids[next]), app::readParam(new_cfg, info(ids[next])), st),
                           a.value_bits);
      CHECK(sameAs(old_cfg, b.cfg));  // a Set never touches the configuration
    }
    if (period == 7) {
      proto::ParamAck a;
      CHECK_FALSE(b.send(ParamOp::Commit, static_cast<std::uint16_t>(kN), 0, a));
      committed = true;
    }
    CanFrame f;
    const app::ParamApplyResult r = b.server.applyPending(b.cfg, b.armed, f);
    CHECK_EQUAL(period == 7, r.ack);
    // The step.
    const bool is_old = sameAs(old_cfg, b.cfg);
    const bool is_new = sameAs(new_cfg, b.cfg);
    CHECK_TRUE(is_old != is_new);
    CHECK_EQUAL(committed, is_new);
    old_steps += is_old ? 1U : 0U;
    new_steps += is_new ? 1U : 0U;
  }
  UNSIGNED_LONGS_EQUAL(7, old_steps);
  UNSIGNED_LONGS_EQUAL(5, new_steps);
  CHECK(!(old_cfg.controller.ntsm[2].j == b.cfg.controller.ntsm[2].j));
}

TEST(ParamServer, RequestSequenceRestartsAfterTheIdleTime) {
  Bench<double> b;
  proto::ParamAck a;
  CHECK_TRUE(b.send(ParamOp::Get, kBetaX, 0, a));
  // A new tool run counts from 0 again: within the idle time its first frame is a repeat...
  b.req = proto::ParamRequestEncoder{};
  b.now_us = app::ParamDefaults::kRequestIdleResetUs;
  CHECK_FALSE(b.send(ParamOp::Get, kBetaX, 0, a));
  UNSIGNED_LONGS_EQUAL(1, b.server.frameErrors().counter);
  // ...after it, the sequence restarts.
  b.req = proto::ParamRequestEncoder{};
  b.now_us = 2 * app::ParamDefaults::kRequestIdleResetUs + 1U;
  b.acks.resetSequence();
  CHECK_TRUE(b.send(ParamOp::Get, kBetaX, 0, a));
  // Other ids are not ours.
  CanFrame other;
  other.id = 0x100;
  other.len = 8;
  CanFrame out;
  CHECK_FALSE(b.server.onFrame(other, b.cfg, false, 0, out));
}

namespace {

/// Random requests of every kind against a server, applyPending() between them with the armed
/// state changing at random: the configuration changes only in applyPending(), stays inside every
/// range and the freshness rules, and never changes a guarded parameter while armed.
template <class T>
void randomRequestsKeepTheConfigurationValid(std::uint32_t seed) {
  Bench<T> b;
  std::uint32_t s = seed;
  auto next = [&s]() {
    s ^= s << 13U;
    s ^= s >> 17U;
    s ^= s << 5U;
    return s;
  };
  std::size_t applied = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::uint32_t r = next();
    const std::uint16_t key = (r & 3U) == 0U ? static_cast<std::uint16_t>(next())
                                             : app::kParams[next() % app::kParamCount].id;
    // Values near the value in force (the armed bound), near the range's bounds, or any bits.
    std::uint32_t value = next();
    const app::ParamInfo* p = app::paramIndex(key) < app::kParamCount ? &info(key) : nullptr;
    if (p != nullptr && (r & 0x30U) != 0U) {
      proto::WireStatus st{};
      const float now = floatOf(app::paramToWire(*p, app::readParam(b.cfg, *p), st));
      const float pick[] = {now * 1.05F, now * 0.97F, now * 1.5F, p->min, p->max, now + 1.0F, now - 1.0F};
      value = bitsOf(pick[next() % 7U]);
    }
    const ParamOp ops[] = {ParamOp::Set, ParamOp::Set, ParamOp::Set, ParamOp::Get, ParamOp::List,
                           ParamOp::Commit, ParamOp::Abort, static_cast<ParamOp>(7)};
    const ParamOp op = ops[(r >> 8U) % 8U];
    const std::uint16_t commit_key =
        (r & 0x100U) != 0U ? static_cast<std::uint16_t>(b.server.stagedCount()) : static_cast<std::uint16_t>(r >> 20U);
    const app::TaskConfig<T> before = b.cfg;
    proto::ParamAck a;
    CanFrame f;
    b.req.encode({static_cast<std::uint8_t>(op), op == ParamOp::Commit ? commit_key : key, value}, f);
    CanFrame out;
    (void)b.server.onFrame(f, b.cfg, b.armed, b.now_us, out);
    for (const app::ParamInfo& q : app::kParams) {
      const auto x = app::readParam(before, q);
      const auto y = app::readParam(b.cfg, q);
      CHECK(x.real == y.real && x.count == y.count);  // onFrame never writes
    }
    if ((r & 0xC0000U) == 0U) b.armed = !b.armed;
    if ((r & 0x3000U) != 0U) continue;
    const app::ParamApplyResult res = b.server.applyPending(b.cfg, b.armed, out);
    applied += res.applied;
    CHECK(app::validate(app::freshnessOf(b.cfg)) == app::FreshnessError::kOk);
    for (const app::ParamInfo& q : app::kParams) {
      const auto x = app::readParam(before, q);
      const auto y = app::readParam(b.cfg, q);
      const bool changed = !(x.real == y.real) || x.count != y.count;
      if (changed) {
        CHECK(res.applied > 0U);
        CHECK((res.changed & app::changeOf(q)) != 0U);
        CHECK(!(b.armed && q.armed == app::ArmedRule::kRefused));
        proto::WireStatus st{};
        app::ParamValue<T> back;
        CHECK(ParamReason::Ok == app::paramFromWire(q, app::paramToWire(q, y, st), back));
      }
    }
    b.now_us += 50000U;
  }
  CHECK(applied > 100U);  // the sequence exercised real commits
}

}  // namespace

TEST(ParamServer, RandomRequestsKeepTheConfigurationValidDouble) { randomRequestsKeepTheConfigurationValid<double>(1U); }
TEST(ParamServer, RandomRequestsKeepTheConfigurationValidFloat) { randomRequestsKeepTheConfigurationValid<float>(2U); }
TEST(ParamServer, RandomRequestsKeepTheConfigurationValidFixed) {
  randomRequestsKeepTheConfigurationValid<auv::Q16_16>(3U);
}
