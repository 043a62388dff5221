// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the frame stream into ControlTask, in every scalar (double, float, Q16.16),
// over the in-memory bus, with the clock in the harness's hands. The input (fuzz_format.hpp,
// TaskOp) decides which frames arrive and how far time moves between them: normal periods,
// samples with lost frames or odd index steps, arbitrary frames, bit-exact replays of frames sent
// earlier, and restarts of the navigation node.
//
// Oracles (each a FINDING line and abort on failure; docs/fuzzing.md):
//   emitted-frame     every frame the task sends is a controller message that the project's own
//                     receivers accept: ThrusterCommandAssembler (E2E, range; a Mismatch of the
//                     sample-index bookkeeping is allowed, not a finding) and StatusReceiver
//                     (E2E, range); the bus never refuses one (txFailures() stays 0)
//   step-count        stepsRun() moves by at most one per call, and onFrame() returns true
//                     exactly when it moved
//   finite            lastStep().output.tau, .u_virtual and .tau_applied are finite, always
//   thrust-fresh      a command set with a non-zero command is sent only within the sensor
//                     timeout of a step (the time passed to the call where stepsRun() moved)
//   reference-monotonic  lastStep().step never decreases over the run
//   reference-ahead   (step - first step) * period <= elapsed + elapsed / 100 + 1.5 period, with
//                     elapsed = now - time of the first step: the reference never runs ahead of
//                     the controller's own clock by more than freshness.hpp allows (reference
//                     step min(index step, kc(now)), kc rounding to the nearest period: h / 2;
//                     the epoch moves one period back at most once per 100 samples acted on, the
//                     first time at once: h, then drift up to 1 %)
#include <cinttypes>
#include <cstddef>
#include <cstdint>

#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/app/control_task.hpp"
#include "auv/core/mission_transfer.hpp"
#include "auv/core/param_protocol.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/protocol_sup.hpp"
#include "auv/core/telemetry.hpp"
#include "auv/hal/memory_can.hpp"
#include "fuzz_check.hpp"
#include "fuzz_format.hpp"

namespace {

using namespace auv;
using fuzz::Input;
using fuzz::TaskOp;

/// The task starts at 1 s of harness time, so that "time since" arithmetic never goes below 0.
constexpr std::uint64_t kStartUs = 1000000;
/// Samples the harness remembers for Replay (a sample is 4 frames).
constexpr std::size_t kHistory = 64;
/// Receive rings of the bus: the harness drains after every call, a call sends at most 5 frames.
constexpr std::size_t kQueueDepth = 64;
/// The NAV node's start values and per-period drift (raw LSBs: 1e-4 m, 1e-4 rad).
constexpr proto::NavSampleRaw kNavStart{0, 1000, -2000, 3000, 100, -200};
constexpr std::int32_t kDriftX = 100, kDriftY = 50, kDriftZ = 10, kDriftPsi = 10;
/// The clock drift the freshness rules absorb (freshness.hpp rule 3: below 1 %): elapsed / 100.
constexpr std::uint64_t kDriftDivisor = 100;

template <class I>
I clampTo(std::int64_t v, std::int64_t lo, std::int64_t hi) {
  return static_cast<I>(v < lo ? lo : (v > hi ? hi : v));
}

template <class T>
class Harness {
 public:
  Harness(LawKind law, const char* scalar)
      : cfg_(app::withoutSupervisor(app::defaultTaskConfig<T>(law))), store_(cfg_), task_(bus_.endpoint(1), store_), scalar_(scalar) {}

  void run(Input& in) {
    AUV_FUZZ_CHECK(task_.start(now_), "start", "%s: start() refused the default configuration", scalar_);
    while (!in.empty()) {
      switch (static_cast<TaskOp>(in.u8() % fuzz::kTaskOpCount)) {
        case TaskOp::Period:
          now_ += cfg_.period_us;
          nav_.sample_index = static_cast<std::uint16_t>(nav_.sample_index + 1U);
          nav_.x = clampTo<std::int32_t>(std::int64_t{nav_.x} + kDriftX, -proto::kPositionRawMax, proto::kPositionRawMax);
          nav_.y = clampTo<std::int32_t>(std::int64_t{nav_.y} + kDriftY, -proto::kPositionRawMax, proto::kPositionRawMax);
          nav_.z = clampTo<std::int32_t>(std::int64_t{nav_.z} + kDriftZ, proto::kDepthRawMin, proto::kDepthRawMax);
          nav_.psi = wrapHeading(std::int32_t{nav_.psi} + kDriftPsi);
          sendSample(0U);
          tick();
          break;
        case TaskOp::Tick:
          now_ += std::uint64_t{in.u16()} * fuzz::kTickUnitUs;
          tick();
          break;
        case TaskOp::Sample: {
          nav_.sample_index = static_cast<std::uint16_t>(nav_.sample_index + in.i8());
          nav_.x = clampTo<std::int32_t>(std::int64_t{nav_.x} + in.i16(), -proto::kPositionRawMax, proto::kPositionRawMax);
          nav_.y = clampTo<std::int32_t>(std::int64_t{nav_.y} + in.i16(), -proto::kPositionRawMax, proto::kPositionRawMax);
          nav_.z = clampTo<std::int32_t>(std::int64_t{nav_.z} + in.i16(), proto::kDepthRawMin, proto::kDepthRawMax);
          nav_.theta = clampTo<std::int16_t>(std::int64_t{nav_.theta} + in.i8(), -proto::kPitchRawMax, proto::kPitchRawMax);
          nav_.psi = wrapHeading(std::int32_t{nav_.psi} + in.i8());
          sendSample(in.u8());
          break;
        }
        case TaskOp::Raw:
          deliver(fuzz::readFrame(in));
          break;
        case TaskOp::Replay: {
          const std::size_t back = in.u8() % kHistory;
          std::uint8_t mask = in.u8();
          if (mask == 0U) mask = 0x0FU;
          if (back >= sent_) break;
          const Sent& s = history_[(sent_ - 1U - back) % kHistory];
          for (std::size_t i = 0; i < proto::kNavFrameCount; ++i)
            if ((mask & (1U << i)) != 0U) deliver(s.frames[i]);
          break;
        }
        case TaskOp::Restart:
          enc_ = proto::NavEncoder{};
          nav_.sample_index = in.u16();
          break;
      }
    }
  }

 private:
  struct Sent {
    CanFrame frames[proto::kNavFrameCount];
  };

  static std::int16_t wrapHeading(std::int32_t psi) {
    constexpr std::int32_t kTurn = 2 * proto::kHeadingRawMax;
    if (psi > proto::kHeadingRawMax) psi -= kTurn;
    if (psi < -proto::kHeadingRawMax) psi += kTurn;
    return clampTo<std::int16_t>(psi, -proto::kHeadingRawMax, proto::kHeadingRawMax);
  }

  /// The NAV node encodes nav_ with the project's encoder and sends the frames not in skip.
  void sendSample(std::uint8_t skip) {
    Sent& s = history_[sent_ % kHistory];
    enc_.encode(nav_, s.frames);
    ++sent_;
    for (std::size_t i = 0; i < proto::kNavFrameCount; ++i)
      if ((skip & (1U << i)) == 0U) deliver(s.frames[i]);
  }

  /// One frame onto the bus from the NAV side; every frame the task's endpoint receives goes to
  /// onFrame() at the current time. Frames the bus refuses (len > 8) never arrive; error frames
  /// are what the task's port would report.
  void deliver(const CanFrame& f) {
    if ((f.flags & kCanFlagError) != 0U) {
      bus_.endpoint(1).injectErrorFrame(f.id);
    } else {
      (void)bus_.endpoint(0).push(~std::uint64_t{0}, f);
    }
    CanFrame got;
    while (bus_.endpoint(1).pop(got) == hal::PopResult::Received) {
      const bool ran = task_.onFrame(got, now_);
      afterCall(true, ran);
    }
  }

  void tick() {
    task_.onTick(now_);
    afterCall(false, false);
  }

  void afterCall(bool from_frame, bool ran) {
    const std::uint32_t steps = task_.stepsRun();
    AUV_FUZZ_CHECK(steps - steps_ <= 1U, "step-count", "%s: stepsRun() moved %" PRIu32 " -> %" PRIu32 " in one call",
                   scalar_, steps_, steps);
    if (from_frame) {
      AUV_FUZZ_CHECK(ran == (steps != steps_), "step-count", "%s: onFrame() returned %d, stepsRun() %" PRIu32 " -> %" PRIu32,
                     scalar_, ran ? 1 : 0, steps_, steps);
    }
    if (steps != steps_) onStep();
    steps_ = steps;
    checkFinite();
    drain();
  }

  void onStep() {
    const std::uint32_t step = task_.lastStep().step;
    const std::uint64_t period = cfg_.period_us;
    const std::uint64_t ref_us = std::uint64_t{step} * period;
    if (!have_step_) {
      have_step_ = true;
      first_ref_us_ = ref_us;
      first_step_now_us_ = now_;
    } else {
      AUV_FUZZ_CHECK(step >= last_step_, "reference-monotonic",
                     "%s: reference step went back %" PRIu32 " -> %" PRIu32 " (%.2f s -> %.2f s) at clock %.6f s",
                     scalar_, last_step_, step, 1e-6 * static_cast<double>(std::uint64_t{last_step_} * period),
                     1e-6 * static_cast<double>(ref_us), 1e-6 * static_cast<double>(now_ - kStartUs));
    }
    const std::uint64_t ref_elapsed_us = ref_us - first_ref_us_;
    const std::uint64_t clock_elapsed_us = now_ - first_step_now_us_;
    const std::uint64_t allowed_us = clock_elapsed_us + clock_elapsed_us / kDriftDivisor + period + period / 2U;
    AUV_FUZZ_CHECK(ref_elapsed_us <= allowed_us, "reference-ahead",
                   "%s: reference at %.3f s after the first step, the controller's clock at %.6f s "
                   "(sample index %u, step %" PRIu32 ", first step %" PRIu64 ")",
                   scalar_, 1e-6 * static_cast<double>(ref_elapsed_us), 1e-6 * static_cast<double>(clock_elapsed_us),
                   static_cast<unsigned>(task_.lastStep().sample_index), step, first_ref_us_ / period);
    last_step_ = step;
    last_step_now_us_ = now_;
  }

  void checkFinite() const {
    using M = Math<T>;
    const app::StepInfo<T>& s = task_.lastStep();
    for (Eigen::Index k = 0; k < Eigen::Index(kNumChannels); ++k) {
      AUV_FUZZ_CHECK(M::isFinite(s.output.tau(k)) && M::isFinite(s.output.u_virtual(k)) &&
                         M::isFinite(s.tau_applied(k)),
                     "finite", "%s: non-finite output in channel %d after step %" PRIu32 ": tau %g u %g applied %g",
                     scalar_, static_cast<int>(k), s.step, M::toDouble(s.output.tau(k)),
                     M::toDouble(s.output.u_virtual(k)), M::toDouble(s.tau_applied(k)));
    }
  }

  /// Decodes what the task sent as an ESC and a monitor would.
  void drain() {
    AUV_FUZZ_CHECK(task_.txFailures() == 0U, "emitted-frame", "%s: %" PRIu32 " frames refused by the bus", scalar_,
                   task_.txFailures());
    CanFrame f;
    while (bus_.endpoint(0).pop(f) == hal::PopResult::Received) {
      const proto::FrameStatus esc = esc_.push(f);
      const proto::FrameStatus mon = monitor_.push(f);
      if (esc != proto::FrameStatus::NotHandled) {
        AUV_FUZZ_CHECK(esc == proto::FrameStatus::Accepted || esc == proto::FrameStatus::Mismatch, "emitted-frame",
                       "%s: ThrCmd 0x%03" PRIx32 " rejected by the ESC's assembler (status %u)", scalar_, f.id,
                       static_cast<unsigned>(esc));
      } else if (mon == proto::FrameStatus::NotHandled) {
        // The controller's other messages (docs/protocol.md): arming state, mission and
        // parameter answers, telemetry; each must pass its receiver's checks.
        proto::ParamAck pa;
        const bool arm = arm_.push(f) == proto::FrameStatus::Accepted;
        const proto::FrameStatus par = arm ? proto::FrameStatus::NotHandled : param_.push(f, pa);
        const mission::MisAckReceiver::Result mis =
            arm || par != proto::FrameStatus::NotHandled ? mission::MisAckReceiver::Result::NotHandled : mission_.push(f);
        const proto::tlm::TelemetryReceiver::Result tlm = arm || par != proto::FrameStatus::NotHandled ||
                                                                  mis != mission::MisAckReceiver::Result::NotHandled
                                                              ? proto::tlm::TelemetryReceiver::Result::NotTelemetry
                                                              : telemetry_.onFrame(f);
        AUV_FUZZ_CHECK(arm || par == proto::FrameStatus::Accepted || mis == mission::MisAckReceiver::Result::Taken ||
                           tlm == proto::tlm::TelemetryReceiver::Result::Added ||
                           tlm == proto::tlm::TelemetryReceiver::Result::Completed,
                       "emitted-frame", "%s: the task sent id 0x%03" PRIx32 ", not a controller message it passes",
                       scalar_, f.id);
        proto::ArmReport ar;
        (void)arm_.pop(ar);
        mission::MissionAck ma;
        (void)mission_.popAck(ma);
      } else {
        AUV_FUZZ_CHECK(mon == proto::FrameStatus::Accepted, "emitted-frame",
                       "%s: status frame 0x%03" PRIx32 " rejected by the monitor (status %u)", scalar_, f.id,
                       static_cast<unsigned>(mon));
      }
      proto::ThrusterCommandRaw cmd;
      if (esc_.popCommand(cmd)) {
        bool thrust = false;
        for (std::size_t i = 0; i < cmd.count; ++i) thrust = thrust || cmd.cmd[i] != 0;
        const std::uint64_t timeout_us = std::uint64_t{cfg_.sensor_timeout_periods} * cfg_.period_us;
        AUV_FUZZ_CHECK(!thrust || (have_step_ && now_ - last_step_now_us_ < timeout_us), "thrust-fresh",
                       "%s: non-zero thrust (index %u) at %.6f s, last step %s at %.6f s, timeout %.3f s", scalar_,
                       static_cast<unsigned>(cmd.sample_index), 1e-6 * static_cast<double>(now_ - kStartUs),
                       have_step_ ? "" : "(none)", 1e-6 * static_cast<double>(last_step_now_us_ - kStartUs),
                       1e-6 * static_cast<double>(timeout_us));
      }
      proto::ControllerStatus st;
      (void)monitor_.popStatus(st);
      proto::ErrorCounters ec;
      (void)monitor_.popErrors(ec);
    }
  }

  hal::MemoryCanBus<2, kQueueDepth> bus_;
  app::TaskConfig<T> cfg_;
  app::TaskStore<T> store_;
  app::ControlTask<T> task_;
  const char* scalar_;
  proto::NavEncoder enc_;
  proto::NavSampleRaw nav_ = kNavStart;
  Sent history_[kHistory]{};
  std::size_t sent_ = 0;
  proto::ThrusterCommandAssembler esc_{static_cast<std::uint8_t>(kNumThrusters)};
  proto::StatusReceiver monitor_;
  proto::CtrlArmReceiver arm_;
  proto::ParamAckDecoder param_;
  mission::MisAckReceiver mission_;
  proto::tlm::TelemetryReceiver telemetry_;
  std::uint64_t now_ = kStartUs;
  std::uint32_t steps_ = 0;
  bool have_step_ = false;
  std::uint32_t last_step_ = 0;
  std::uint64_t first_ref_us_ = 0;
  std::uint64_t first_step_now_us_ = 0;
  std::uint64_t last_step_now_us_ = 0;
};

template <class T>
void runOne(Input& in, LawKind law, const char* scalar) {
  Harness<T> h(law, scalar);
  h.run(in);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  const std::uint8_t scalar = static_cast<std::uint8_t>(in.u8() % 3U);
  const LawKind law = (in.u8() & 1U) != 0U ? LawKind::kLadrc : LawKind::kNtsm;
  switch (scalar) {
    case 0: runOne<double>(in, law, "double"); break;
    case 1: runOne<float>(in, law, "float"); break;
    default: runOne<Q16_16>(in, law, "q16.16"); break;
  }
  return 0;
}
