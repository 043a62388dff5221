// SPDX-License-Identifier: Apache-2.0
#include "auv/core/protocol.hpp"

namespace auv::proto {

template ValueStatus toRaw<float>(const NavSample<float>&, NavSampleRaw&) noexcept;
template ValueStatus toRaw<double>(const NavSample<double>&, NavSampleRaw&) noexcept;
template NavSample<float> toPhysical<float>(const NavSampleRaw&, const NavOriginRaw&) noexcept;
template NavSample<double> toPhysical<double>(const NavSampleRaw&, const NavOriginRaw&) noexcept;
template ValueStatus thrusterToRaw<float>(float, std::int16_t&) noexcept;
template ValueStatus thrusterToRaw<double>(double, std::int16_t&) noexcept;

namespace {

constexpr std::size_t kNavFirst = static_cast<std::size_t>(Message::NavPosX);
constexpr std::size_t kThrFirst = static_cast<std::size_t>(Message::ThrCmd01);
constexpr std::uint8_t kNavFullMask = 0x0FU;

template <class I>
constexpr I clampRaw(I v, I lo, I hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

/// One drop of a kind: its counter n (one of c's, saturating) and its fault bit in c.seen, which
/// is set whether or not the counter still moves.
void countInto(ErrorCounters& c, std::uint8_t& n, std::uint16_t seen_bit) {
  if (n < 0xFFU) ++n;
  c.seen = static_cast<std::uint16_t>(c.seen | seen_bit);
}

/// A fresh frame for message m: id, len 8, all data 0.
CanFrame blankFrame(Message m) {
  CanFrame f;
  f.id = info(m).can_id;
  f.len = static_cast<std::uint8_t>(e2e::kProtectedLen);
  return f;
}

/// Every message's send-side protection, with its data id's CRC seed computed at compile time
/// (a sender's counter step is always 1).
struct SendConfigs {
  e2e::Config of[kMessageCount];
};

constexpr SendConfigs makeSendConfigs() {
  SendConfigs t{};
  for (std::size_t i = 0; i < kMessageCount; ++i) t.of[i] = e2e::Config{kMessages[i].data_id, 1U};
  return t;
}

constexpr SendConfigs kSendConfigs = makeSendConfigs();

void protectAs(Message m, e2e::ProtectState& st, CanFrame& f) {
  e2e::protect(kSendConfigs.of[static_cast<std::size_t>(m)], st, f);
}

/// True if the catalogue's messages [first, first + n) are in enum order with consecutive CAN
/// ids, so that a frame's slot among them is its id's offset from the first one's.
constexpr bool consecutiveIds(std::size_t first, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const MessageInfo& m = kMessages[first + i];
    if (static_cast<std::size_t>(m.message) != first + i || m.can_id != kMessages[first].can_id + i) {
      return false;
    }
  }
  return true;
}
constexpr std::size_t kStatusFirst = static_cast<std::size_t>(Message::CtrlStatus);
/// NavAtt's slot among the navigation messages: the one frame with two 16-bit values.
constexpr std::size_t kNavAttSlot = static_cast<std::size_t>(Message::NavAtt) - kNavFirst;
static_assert(consecutiveIds(kNavFirst, kNavFrameCount), "NavPosX..NavAtt: consecutive ids");
static_assert(consecutiveIds(kThrFirst, kThrusterFrameMax), "ThrCmd01..ThrCmd67: consecutive ids");
static_assert(consecutiveIds(kStatusFirst, 2U), "CtrlStatus, CtrlErrors: consecutive ids");

/// Common receive path: the frame's slot in [first, first + n), a range of consecutive ids
/// (consecutiveIds(), asserted above for every range used); extended and error frames are not
/// ours. False, slot untouched, for a frame outside the range.
bool slotFor(const CanFrame& f, std::size_t first, std::size_t n, std::size_t& slot) {
  if ((f.flags & (kCanFlagExtended | kCanFlagError)) != 0U) return false;
  // An id below the first wraps to a large offset: one compare for both ends.
  const std::uint32_t offset = f.id - kMessages[first].can_id;
  if (offset >= n) return false;
  slot = offset;
  return true;
}

bool inRange(std::int32_t v, std::int32_t lo, std::int32_t hi) { return v >= lo && v <= hi; }

/// Writes navigation frame slot's values (a: x, y, z or theta; b: psi, NavAtt only) and the
/// sample index into s.
void applyNavFields(std::size_t slot, std::int32_t a, std::int32_t b, std::uint16_t index, NavSampleRaw& s) {
  switch (static_cast<Message>(kNavFirst + slot)) {
    case Message::NavPosX:
      s.x = a;
      break;
    case Message::NavPosY:
      s.y = a;
      break;
    case Message::NavDepth:
      s.z = a;
      break;
    default:
      s.theta = static_cast<std::int16_t>(a);
      s.psi = static_cast<std::int16_t>(b);
      break;
  }
  s.sample_index = index;
}

}  // namespace

void countError(ErrorCounters& c, FrameStatus st) noexcept {
  switch (st) {
    case FrameStatus::Accepted:
    case FrameStatus::NotHandled:
      break;
    case FrameStatus::WrongLength:
      countInto(c, c.length, fault::kLengthErrorSeen);
      break;
    case FrameStatus::BadCrc:
      countInto(c, c.crc, fault::kCrcErrorSeen);
      break;
    case FrameStatus::BadCounter:
    case FrameStatus::Repeated:
    case FrameStatus::Skipped:
      countInto(c, c.counter, fault::kCounterErrorSeen);
      break;
    case FrameStatus::OutOfRange:
      countInto(c, c.range, fault::kRangeErrorSeen);
      break;
    case FrameStatus::Mismatch:
      countInto(c, c.mismatch, fault::kMismatchSeen);
      break;
    case FrameStatus::Stale:
      countInto(c, c.stale, fault::kStaleSampleSeen);
      break;
  }
}

FrameStatus fromE2e(e2e::Status st) noexcept {
  switch (st) {
    case e2e::Status::Ok:
    case e2e::Status::OkSomeLost:
    case e2e::Status::Initial:
      return FrameStatus::Accepted;
    case e2e::Status::WrongLength:
      return FrameStatus::WrongLength;
    case e2e::Status::BadCrc:
      return FrameStatus::BadCrc;
    case e2e::Status::BadCounter:
      return FrameStatus::BadCounter;
    case e2e::Status::Repeated:
      return FrameStatus::Repeated;
    case e2e::Status::Skipped:
      return FrameStatus::Skipped;
  }
  return FrameStatus::BadCounter;
}

// ---------------------------------------------------------------------------------------------

void NavEncoder::encode(const NavSampleRaw& s, CanFrame (&frames)[kNavFrameCount]) noexcept {
  const std::int32_t x = clampRaw(s.x, -kPositionRawMax, kPositionRawMax);
  const std::int32_t y = clampRaw(s.y, -kPositionRawMax, kPositionRawMax);
  const std::int32_t z = clampRaw(s.z, kDepthRawMin, kDepthRawMax);
  const std::int16_t th = clampRaw(s.theta, static_cast<std::int16_t>(-kPitchRawMax), kPitchRawMax);
  const std::int16_t ps = clampRaw(s.psi, static_cast<std::int16_t>(-kHeadingRawMax), kHeadingRawMax);
  for (std::size_t i = 0; i < kNavFrameCount; ++i) {
    const auto m = static_cast<Message>(kNavFirst + i);
    CanFrame& f = frames[i];
    f = blankFrame(m);
    switch (m) {
      case Message::NavPosX: le::storeI32(&f.data[2], x); break;
      case Message::NavPosY: le::storeI32(&f.data[2], y); break;
      case Message::NavDepth: le::storeI32(&f.data[2], z); break;
      default:
        le::storeI16(&f.data[2], th);
        le::storeI16(&f.data[4], ps);
        break;
    }
    le::storeU16(&f.data[6], s.sample_index);
    protectAs(m, state_[i], f);
  }
}

namespace {
/// The thrusters a set carries: its count, at most the bus's 8.
std::size_t thrustersOf(const ThrusterCommandRaw& cmd) {
  return cmd.count < kMaxThrusters ? cmd.count : kMaxThrusters;
}
}  // namespace

std::size_t ThrusterCommandEncoder::frameCount(const ThrusterCommandRaw& cmd) noexcept {
  return (thrustersOf(cmd) + 1U) / 2U;
}

std::size_t ThrusterCommandEncoder::encode(const ThrusterCommandRaw& cmd,
                                           CanFrame (&frames)[kThrusterFrameMax]) noexcept {
  const std::size_t n = frameCount(cmd);
  for (std::size_t i = 0; i < n; ++i) encodeFrame(cmd, i, frames[i]);
  return n;
}

void ThrusterCommandEncoder::encodeFrame(const ThrusterCommandRaw& cmd, std::size_t i, CanFrame& f) noexcept {
  const std::size_t count = thrustersOf(cmd);
  const std::size_t n = frameCount(cmd);
  if (i >= n) i = n == 0U ? 0U : n - 1U;
  const auto m = static_cast<Message>(kThrFirst + i);
  // Every field written in place (the same bits as blankFrame() and then the fields): this
  // runs for every frame of every control step.
  f.id = info(m).can_id;
  f.flags = 0U;
  f.len = static_cast<std::uint8_t>(e2e::kProtectedLen);
  f.timestamp_us = 0U;
  f.data[0] = 0U;
  f.data[1] = 0U;
  // Both commands in one 32-bit store (the two halves of data[2..5]).
  std::uint32_t both = 0U;
  for (std::size_t k = 0; k < 2U; ++k) {
    const std::size_t t = 2U * i + k;
    const auto v = static_cast<std::int16_t>(t < count ? saturateCommand(cmd.cmd[t]) : 0);
    both |= static_cast<std::uint32_t>(static_cast<std::uint16_t>(v)) << (16U * k);
  }
  le::storeU32(&f.data[2], both);
  le::storeU16(&f.data[6], cmd.sample_index);
  protectAs(m, state_[i], f);
}

void StatusEncoder::encodeStatus(const ControllerStatus& s, CanFrame& f) noexcept {
  f = blankFrame(Message::CtrlStatus);
  const auto mode = static_cast<std::uint8_t>(s.mode);
  f.data[2] = mode <= kModeMax ? mode : static_cast<std::uint8_t>(Mode::Failsafe);
  le::storeU16(&f.data[3], static_cast<std::uint16_t>(s.faults & fault::kDefinedMask));
  le::storeU16(&f.data[5], s.sample_index);
  f.data[7] = s.sample_age;
  protectAs(Message::CtrlStatus, status_state_, f);
}

void StatusEncoder::encodeErrors(const ErrorCounters& c, CanFrame& f) noexcept {
  f = blankFrame(Message::CtrlErrors);
  f.data[2] = c.crc;
  f.data[3] = c.counter;
  f.data[4] = c.length;
  f.data[5] = c.range;
  f.data[6] = c.mismatch;
  f.data[7] = c.incomplete;
  protectAs(Message::CtrlErrors, errors_state_, f);
}

// ---------------------------------------------------------------------------------------------

namespace detail {

SampleTracker::Result SampleTracker::add(std::uint16_t index, std::uint8_t bit, std::uint8_t full,
                                         ErrorCounters& counters) noexcept {
  if (have_newest_) {
    // Sequence arithmetic: the step from newest_ to index, in -32768..32767.
    const auto step = static_cast<std::int16_t>(static_cast<std::uint16_t>(index - newest_));
    if (step == 0) {
      if (completed_ || (mask_ & bit) != 0U) return Result::Mismatch;
      mask_ = static_cast<std::uint8_t>(mask_ | bit);
    } else if (step < 0 && step >= -static_cast<std::int16_t>(kStaleWindow)) {
      return Result::Mismatch;
    } else {
      if (!completed_ && mask_ != 0U) countInto(counters, counters.incomplete, fault::kMismatchSeen);
      newest_ = index;
      mask_ = bit;
      completed_ = false;
    }
  } else {
    have_newest_ = true;
    newest_ = index;
    mask_ = bit;
    completed_ = false;
  }
  if (mask_ == full) {
    completed_ = true;
    return Result::Completed;
  }
  return Result::Added;
}

void SampleTracker::reset() noexcept { *this = SampleTracker{}; }

}  // namespace detail

SensorSampleAssembler::SensorSampleAssembler(std::uint8_t max_delta_counter) noexcept {
  for (std::size_t i = 0; i < kNavFrameCount; ++i) {
    config_[i] = e2e::Config{kMessages[kNavFirst + i].data_id, max_delta_counter};
  }
}

void SensorSampleAssembler::setMaxDeltaCounter(std::uint8_t max_delta_counter) noexcept {
  for (auto& c : config_) c.max_delta_counter = max_delta_counter;
}

FrameStatus SensorSampleAssembler::push(const CanFrame& f) noexcept {
  std::size_t slot = 0;
  if (!slotFor(f, kNavFirst, kNavFrameCount, slot)) return FrameStatus::NotHandled;
  // The sequence state is committed only for a frame that passes every check below (or is
  // Skipped, which records its resync candidate): a dropped frame must not move it.
  e2e::CheckState seq = e2e_[slot];
  const e2e::Status e2e_status = e2e::check(config_[slot], seq, f);
  FrameStatus st = fromE2e(e2e_status);
  if (st != FrameStatus::Accepted) {
    if (st == FrameStatus::Skipped) e2e_[slot] = seq;
    countError(counters_, st);
    return st;
  }
  // The frame's values, kept apart until it is accepted (applyNavFields()).
  const std::int32_t a =
      slot == kNavAttSlot ? std::int32_t{le::loadI16(&f.data[2])} : le::loadI32(&f.data[2]);
  const std::int32_t b = le::loadI16(&f.data[4]);
  bool ok = true;
  switch (static_cast<Message>(kNavFirst + slot)) {
    case Message::NavPosX:
    case Message::NavPosY:
      ok = a >= -kPositionRawMax;
      break;
    case Message::NavDepth:
      ok = inRange(a, kDepthRawMin, kDepthRawMax);
      break;
    default:
      ok = inRange(a, -kPitchRawMax, kPitchRawMax) && inRange(b, -kHeadingRawMax, kHeadingRawMax);
      break;
  }
  if (!ok) {
    st = FrameStatus::OutOfRange;
    countError(counters_, st);
    return st;
  }
  const std::uint16_t index = le::loadU16(&f.data[6]);
  if (window_) {
    const auto ahead = static_cast<std::uint16_t>(index - window_base_);
    if (ahead == 0U || ahead > window_ahead_) {
      if (ahead == 0U && e2e_status != e2e::Status::Initial) {
        // The last sample's index again under a fresh counter (a duplicate on the bus repeats
        // the counter and is Repeated above). Once every message of the sample has done so,
        // the source is stuck on that sample; one odd frame is only stale.
        e2e_[slot] = seq;
        repeated_mask_ = static_cast<std::uint8_t>(repeated_mask_ | (1U << slot));
        if (repeated_mask_ == kNavFullMask) {
          countInto(counters_, counters_.repeated_index, fault::kStaleSampleSeen);
          repeated_sample_ = true;
          repeated_mask_ = 0;
        }
      }
      countError(counters_, FrameStatus::Stale);
      return FrameStatus::Stale;
    }
  }
  const auto bit = static_cast<std::uint8_t>(1U << slot);
  // From here on the frame is the sender's, in sequence: its counter enters the sequence even
  // when its index repeats one already seen (a stuck sender), so that its next frames stay
  // in sequence too.
  e2e_[slot] = seq;
  const detail::SampleTracker::Result tracked = tracker_.add(index, bit, kNavFullMask, counters_);
  if (tracked == detail::SampleTracker::Result::Mismatch) {
    countError(counters_, FrameStatus::Mismatch);
    return FrameStatus::Mismatch;
  }
  switch (tracked) {
    case detail::SampleTracker::Result::Mismatch:
      break;
    case detail::SampleTracker::Result::Added:
      applyNavFields(slot, a, b, index, partial_);
      break;
    case detail::SampleTracker::Result::Completed:
      // The sample's other fields are partial_'s: the tracker has seen their frames.
      latest_ = partial_;
      applyNavFields(slot, a, b, index, latest_);
      fresh_ = true;
      break;
  }
  return FrameStatus::Accepted;
}

bool SensorSampleAssembler::popSample(NavSampleRaw& out) noexcept {
  if (!fresh_) return false;
  out = latest_;
  fresh_ = false;
  return true;
}

void SensorSampleAssembler::reset() noexcept {
  resetSequences();
  tracker_.reset();
  partial_ = NavSampleRaw{};
  fresh_ = false;
}

void SensorSampleAssembler::resetSequences() noexcept {
  for (auto& s : e2e_) s = e2e::CheckState{};
}

void SensorSampleAssembler::setIndexWindow(std::uint16_t base, std::uint16_t max_ahead) noexcept {
  if (!window_ || base != window_base_) repeated_mask_ = 0;
  window_base_ = base;
  window_ahead_ = max_ahead;
  window_ = true;
}

void SensorSampleAssembler::clearIndexWindow() noexcept { window_ = false; }

ThrusterCommandAssembler::ThrusterCommandAssembler(std::uint8_t thruster_count,
                                                   std::uint8_t max_delta_counter) noexcept
    : count_(thruster_count == 0U ? 1U
                                  : (thruster_count > kMaxThrusters ? static_cast<std::uint8_t>(kMaxThrusters)
                                                                    : thruster_count)),
      frames_(static_cast<std::uint8_t>((count_ + 1U) / 2U)) {
  for (std::size_t i = 0; i < kThrusterFrameMax; ++i) {
    config_[i] = e2e::Config{kMessages[kThrFirst + i].data_id, max_delta_counter};
  }
}

FrameStatus ThrusterCommandAssembler::push(const CanFrame& f) noexcept {
  std::size_t slot = 0;
  if (!slotFor(f, kThrFirst, frames_, slot)) return FrameStatus::NotHandled;
  e2e::CheckState seq = e2e_[slot];  // committed only for a frame taken (see the sensor side)
  FrameStatus st = fromE2e(e2e::check(config_[slot], seq, f));
  if (st != FrameStatus::Accepted) {
    if (st == FrameStatus::Skipped) e2e_[slot] = seq;
    countError(counters_, st);
    return st;
  }
  const std::int16_t a = le::loadI16(&f.data[2]);
  const std::int16_t b = le::loadI16(&f.data[4]);
  if (!inRange(a, kThrusterRawMin, kThrusterRawMax) || !inRange(b, kThrusterRawMin, kThrusterRawMax)) {
    countError(counters_, FrameStatus::OutOfRange);
    return FrameStatus::OutOfRange;
  }
  const std::uint16_t index = le::loadU16(&f.data[6]);
  const auto bit = static_cast<std::uint8_t>(1U << slot);
  const auto full = static_cast<std::uint8_t>((1U << frames_) - 1U);
  ThrusterCommandRaw fields = partial_;
  fields.cmd[2U * slot] = a;
  fields.cmd[2U * slot + 1U] = b;
  fields.sample_index = index;
  fields.count = count_;
  e2e_[slot] = seq;  // in sequence, as on the sensor side
  const detail::SampleTracker::Result tracked = tracker_.add(index, bit, full, counters_);
  if (tracked == detail::SampleTracker::Result::Mismatch) {
    countError(counters_, FrameStatus::Mismatch);
    return FrameStatus::Mismatch;
  }
  switch (tracked) {
    case detail::SampleTracker::Result::Mismatch:
      break;
    case detail::SampleTracker::Result::Added:
      partial_ = fields;
      break;
    case detail::SampleTracker::Result::Completed:
      latest_ = fields;
      for (std::size_t t = count_; t < kMaxThrusters; ++t) latest_.cmd[t] = 0;
      fresh_ = true;
      break;
  }
  return FrameStatus::Accepted;
}

bool ThrusterCommandAssembler::popCommand(ThrusterCommandRaw& out) noexcept {
  if (!fresh_) return false;
  out = latest_;
  fresh_ = false;
  return true;
}

void ThrusterCommandAssembler::reset() noexcept {
  for (auto& s : e2e_) s = e2e::CheckState{};
  tracker_.reset();
  partial_ = ThrusterCommandRaw{};
  fresh_ = false;
}

StatusReceiver::StatusReceiver(std::uint8_t max_delta_counter) noexcept
    : max_delta_counter_(max_delta_counter) {}

FrameStatus StatusReceiver::push(const CanFrame& f) noexcept {
  std::size_t slot = 0;
  if (!slotFor(f, kStatusFirst, 2U, slot)) return FrameStatus::NotHandled;
  const Message m = slot == 0U ? Message::CtrlStatus : Message::CtrlErrors;
  const e2e::Config cfg{info(m).data_id, max_delta_counter_};
  e2e::CheckState& live = slot == 0U ? status_e2e_ : errors_e2e_;
  e2e::CheckState seq = live;  // committed only for a frame taken (see the sensor side)
  FrameStatus st = fromE2e(e2e::check(cfg, seq, f));
  if (st != FrameStatus::Accepted) {
    if (st == FrameStatus::Skipped) live = seq;
    countError(counters_, st);
    return st;
  }
  if (m == Message::CtrlStatus) {
    // Reserved bits (mode bits 4..7, fault bits 12..15) are ignored, not rejected.
    const auto mode = static_cast<std::uint8_t>(f.data[2] & 0x0FU);
    const auto faults = static_cast<std::uint16_t>(le::loadU16(&f.data[3]) & fault::kDefinedMask);
    if (mode > kModeMax) {
      countError(counters_, FrameStatus::OutOfRange);
      return FrameStatus::OutOfRange;
    }
    live = seq;
    status_.mode = static_cast<Mode>(mode);
    status_.faults = faults;
    status_.sample_index = le::loadU16(&f.data[5]);
    status_.sample_age = f.data[7];
    status_fresh_ = true;
  } else {
    live = seq;
    errors_.crc = f.data[2];
    errors_.counter = f.data[3];
    errors_.length = f.data[4];
    errors_.range = f.data[5];
    errors_.mismatch = f.data[6];
    errors_.incomplete = f.data[7];
    errors_fresh_ = true;
  }
  return FrameStatus::Accepted;
}

bool StatusReceiver::popStatus(ControllerStatus& out) noexcept {
  if (!status_fresh_) return false;
  out = status_;
  status_fresh_ = false;
  return true;
}

bool StatusReceiver::popErrors(ErrorCounters& out) noexcept {
  if (!errors_fresh_) return false;
  out = errors_;
  errors_fresh_ = false;
  return true;
}

void StatusReceiver::reset() noexcept {
  status_e2e_ = e2e::CheckState{};
  errors_e2e_ = e2e::CheckState{};
  status_fresh_ = false;
  errors_fresh_ = false;
}

}  // namespace auv::proto
