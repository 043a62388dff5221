// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: every receiver of the protocol (SensorSampleAssembler,
// ThrusterCommandAssembler, StatusReceiver) and e2e::check / e2e::protect alone, fed arbitrary
// frame sequences (fuzz_format.hpp). Each receiver runs beside a reference model written here
// from the contracts in e2e.hpp and protocol.hpp (a bitwise CRC, not e2e.cpp's table), and
// every push is compared with it.
//
// Oracles (FINDING line and abort on failure; docs/fuzzing.md):
//   e2e-model        e2e::check returns the model's status for every frame and state (length,
//                    CRC, counter value, sequence with the clamped max delta, the resync
//                    candidate: Skipped records it and leaves the sequence, a frame 1..max delta
//                    after it and not in sequence is Initial), changes the state only for
//                    accepted frames and Skipped; crc8SaeJ1850 equals the bitwise CRC; a frame
//                    after protect() passes check() as Ok from the previous counter
//   accepted-e2e     no frame a receiver accepts fails the model's E2E check; a frame failing it
//                    gets exactly the model's status; frames of other ids are NotHandled. The
//                    model checks on a copy of the slot's state and commits it only for a frame
//                    taken (Accepted, Mismatch), a Skipped one and a Stale one of the window's
//                    base index with a fresh (not Initial) counter
//   no-trace         the same verdicts, named so when a frame of the slot passed E2E and was
//                    dropped (OutOfRange, Stale) since its state was last committed: the
//                    receiver let a dropped frame move its sequence
//   range            an accepted frame has every field in range (an out-of-range field gives
//                    OutOfRange); a completed sample, command set or status is in range
//   window           with setIndexWindow(base, max_ahead), a frame passing E2E and range whose
//                    index is not base + 1 .. base + max_ahead is Stale, any other not
//   completed-fields a completed sample / command set / status / error frame holds exactly the
//                    fields of the last accepted frames of its index (unused thrusters 0)
//   counters         each push moves only the counter of its status, by one, saturating at 255
//                    (never wrapping; Stale moves `stale`); `incomplete` moves by at most one and
//                    only on an accepted frame; `repeated_index` moves by one exactly when the
//                    model's fourth slot repeats the base index under a fresh counter, and
//                    the sensor receiver's takeRepeatedSample() is true after exactly that push
//                    (also at 255); `seen` keeps its bits and gains exactly those of the kinds
//                    counted, also where a counter stays at 255; reset(), resetSequences() and
//                    the window calls keep the counters
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"
#include "fuzz_check.hpp"
#include "fuzz_format.hpp"

namespace {

using namespace auv;
using fuzz::Input;
using proto::FrameStatus;

// ---------------------------------------------------------------------------------------------
// The reference model of e2e.hpp

std::uint8_t bitwiseCrc(const std::uint8_t* p, std::size_t n) {
  std::uint8_t crc = 0xFFU;
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint8_t>(crc ^ p[i]);
    for (int b = 0; b < 8; ++b)
      crc = static_cast<std::uint8_t>((crc & 0x80U) != 0U ? (crc << 1U) ^ 0x1DU : crc << 1U);
  }
  return static_cast<std::uint8_t>(crc ^ 0xFFU);
}

std::uint8_t modelFrameCrc(std::uint16_t data_id, const CanFrame& f) {
  std::uint8_t bytes[9] = {static_cast<std::uint8_t>(data_id & 0xFFU), static_cast<std::uint8_t>(data_id >> 8U)};
  std::memcpy(&bytes[2], &f.data[1], 7);
  return bitwiseCrc(bytes, sizeof bytes);
}

struct ModelState {
  bool synced = false;
  std::uint8_t last = 0;
  bool have_candidate = false;
  std::uint8_t candidate = 0;  ///< meaningful only with have_candidate
};

/// The states agree as the contract defines them (the candidate only while there is one).
bool sameState(const e2e::CheckState& a, const ModelState& m) {
  return a.synced == m.synced && a.last_counter == m.last && a.have_candidate == m.have_candidate &&
         (!m.have_candidate || a.candidate == m.candidate);
}

e2e::Status modelCheck(std::uint16_t data_id, std::uint8_t max_delta, ModelState& st, const CanFrame& f) {
  if (f.len != 8U || (f.flags & (kCanFlagRemote | kCanFlagError)) != 0U) return e2e::Status::WrongLength;
  if (modelFrameCrc(data_id, f) != f.data[0]) return e2e::Status::BadCrc;
  const unsigned counter = f.data[1] & 0x0FU;
  if (counter == 15U) return e2e::Status::BadCounter;
  const auto take = [&st, counter](e2e::Status s) {  // an accepted frame: the sequence from it
    st.synced = true;
    st.last = static_cast<std::uint8_t>(counter);
    st.have_candidate = false;
    return s;
  };
  if (!st.synced) return take(e2e::Status::Initial);
  const unsigned md = max_delta == 0U ? 1U : (max_delta > 14U ? 14U : max_delta);
  const unsigned delta = (counter + 15U - st.last) % 15U;
  if (delta == 0U) return e2e::Status::Repeated;
  if (delta <= md) return take(delta == 1U ? e2e::Status::Ok : e2e::Status::OkSomeLost);
  // Out of sequence: Skipped, the sequence stays; in sequence after the candidate: resync.
  const unsigned from_candidate = (counter + 15U - st.candidate) % 15U;
  if (st.have_candidate && from_candidate != 0U && from_candidate <= md) return take(e2e::Status::Initial);
  st.have_candidate = true;
  st.candidate = static_cast<std::uint8_t>(counter);
  return e2e::Status::Skipped;
}

FrameStatus modelFrameStatus(e2e::Status s) {
  switch (s) {
    case e2e::Status::Ok:
    case e2e::Status::OkSomeLost:
    case e2e::Status::Initial: return FrameStatus::Accepted;
    case e2e::Status::WrongLength: return FrameStatus::WrongLength;
    case e2e::Status::BadCrc: return FrameStatus::BadCrc;
    case e2e::Status::BadCounter: return FrameStatus::BadCounter;
    case e2e::Status::Repeated: return FrameStatus::Repeated;
    case e2e::Status::Skipped: return FrameStatus::Skipped;
  }
  return FrameStatus::NotHandled;
}

// ---------------------------------------------------------------------------------------------
// e2e::check and e2e::protect alone

void fuzzE2e(Input& in) {
  static const bool kModelOk = [] {
    const char* s = "123456789";
    return bitwiseCrc(reinterpret_cast<const std::uint8_t*>(s), 9) == 0x4BU;  // e2e.hpp's check value
  }();
  AUV_FUZZ_CHECK(kModelOk, "e2e-model", "the harness's bitwise CRC misses the check value 0x4B");
  while (!in.empty()) {
    const e2e::Config cfg{in.u16(), in.u8()};
    const std::uint8_t last = static_cast<std::uint8_t>(in.u8() % 15U);  // states check() can reach
    const bool synced = (in.u8() & 1U) != 0U;
    const std::uint8_t cand_byte = in.u8();
    const bool have_candidate = (cand_byte & fuzz::kCandidateFlag) != 0U;
    const std::uint8_t candidate = static_cast<std::uint8_t>((cand_byte & 0x7FU) % 15U);
    const std::uint8_t protect_counter = in.u8();
    CanFrame f = fuzz::readFrame(in);

    AUV_FUZZ_CHECK(e2e::crc8SaeJ1850(f.data, f.len > 8U ? 8U : f.len) == bitwiseCrc(f.data, f.len > 8U ? 8U : f.len),
                   "e2e-model", "crc8SaeJ1850 differs from the bitwise CRC over %u bytes", static_cast<unsigned>(f.len));
    e2e::CheckState st{last, synced, candidate, have_candidate};
    const ModelState before{synced, last, have_candidate, candidate};
    ModelState ms = before;
    const e2e::Status got = e2e::check(cfg, st, f);
    const e2e::Status want = modelCheck(cfg.dataId(), cfg.max_delta_counter, ms, f);
    AUV_FUZZ_CHECK(got == want, "e2e-model", "check() gave %u, the model %u (data id 0x%04x, max delta %u, len %u)",
                   static_cast<unsigned>(got), static_cast<unsigned>(want), cfg.dataId(),
                   static_cast<unsigned>(cfg.max_delta_counter), static_cast<unsigned>(f.len));
    const bool may_change = e2e::accepted(got) || got == e2e::Status::Skipped;
    const ModelState& want_st = may_change ? ms : before;
    AUV_FUZZ_CHECK(sameState(st, want_st), "e2e-model",
                   "check() status %u left state (synced %d, last %u, candidate %d:%u), expected (%d, %u, %d:%u)",
                   static_cast<unsigned>(got), st.synced ? 1 : 0, static_cast<unsigned>(st.last_counter),
                   st.have_candidate ? 1 : 0, static_cast<unsigned>(st.candidate), want_st.synced ? 1 : 0,
                   static_cast<unsigned>(want_st.last), want_st.have_candidate ? 1 : 0,
                   static_cast<unsigned>(want_st.candidate));

    // protect() then check() from the counter before: Ok, whatever the frame held.
    e2e::ProtectState ps{protect_counter};
    const std::uint8_t sent = protect_counter <= e2e::kCounterMax ? protect_counter : 0U;
    e2e::protect(cfg, ps, f);
    AUV_FUZZ_CHECK(f.len == 8U && (f.data[1] & 0x0FU) == sent && ps.counter == (sent + 1U) % 15U &&
                       f.data[0] == modelFrameCrc(cfg.dataId(), f),
                   "e2e-model", "protect() with counter %u wrote counter %u, next %u, len %u",
                   static_cast<unsigned>(protect_counter), static_cast<unsigned>(f.data[1] & 0x0FU),
                   static_cast<unsigned>(ps.counter), static_cast<unsigned>(f.len));
    f.flags = 0;
    e2e::CheckState prev{static_cast<std::uint8_t>((sent + 14U) % 15U), true, candidate, have_candidate};
    const e2e::Status rt = e2e::check(cfg, prev, f);
    AUV_FUZZ_CHECK(rt == e2e::Status::Ok, "e2e-model", "a protected frame (counter %u) checked as %u",
                   static_cast<unsigned>(sent), static_cast<unsigned>(rt));
  }
}

// ---------------------------------------------------------------------------------------------
// Receivers

constexpr std::size_t kCounterFields = 8;
constexpr std::size_t kCtrlErrorsFields = 6;  ///< the first six travel in CtrlErrors (bytes 2..7)

void counterArray(const proto::ErrorCounters& c, std::uint8_t (&out)[kCounterFields]) {
  const std::uint8_t v[kCounterFields] = {c.crc,      c.counter,    c.length, c.range,
                                          c.mismatch, c.incomplete, c.stale,  c.repeated_index};
  std::memcpy(out, v, kCounterFields);
}

/// Index into counterArray() of the counter a status belongs to (e2e/protocol.hpp), or -1.
int counterOf(FrameStatus st) {
  switch (st) {
    case FrameStatus::BadCrc: return 0;
    case FrameStatus::BadCounter:
    case FrameStatus::Repeated:
    case FrameStatus::Skipped: return 1;
    case FrameStatus::WrongLength: return 2;
    case FrameStatus::OutOfRange: return 3;
    case FrameStatus::Mismatch: return 4;
    case FrameStatus::Stale: return 6;
    case FrameStatus::Accepted:
    case FrameStatus::NotHandled: break;
  }
  return -1;
}

constexpr int kIncomplete = 5;
constexpr int kRepeatedIndex = 7;

/// The fault::k*Seen bit of each counterArray() field (ErrorCounters::seen).
constexpr std::uint16_t kSeenOf[kCounterFields] = {
    proto::fault::kCrcErrorSeen,    proto::fault::kCounterErrorSeen, proto::fault::kLengthErrorSeen,
    proto::fault::kRangeErrorSeen,  proto::fault::kMismatchSeen,     proto::fault::kMismatchSeen,
    proto::fault::kStaleSampleSeen, proto::fault::kStaleSampleSeen};

/// repeated_sample: the model says this frame completes a sample of repeated base indices.
/// took_repeated: what the sensor receiver's takeRepeatedSample() said after the push, where the
/// model knows (null: it does not).
void checkCounters(const proto::ErrorCounters& before, const proto::ErrorCounters& after, FrameStatus st,
                   const char* who, bool repeated_sample = false, const bool* took_repeated = nullptr) {
  std::uint8_t b[kCounterFields], a[kCounterFields];
  counterArray(before, b);
  counterArray(after, a);
  const int own = counterOf(st);
  // seen: the bit of every kind counted, also at 255 where the counter stays; the others kept.
  std::uint16_t must = 0;
  if (own >= 0) must = static_cast<std::uint16_t>(must | kSeenOf[own]);
  if (repeated_sample) must = static_cast<std::uint16_t>(must | kSeenOf[kRepeatedIndex]);
  if (a[kIncomplete] != b[kIncomplete]) must = static_cast<std::uint16_t>(must | kSeenOf[kIncomplete]);
  const std::uint16_t may =
      static_cast<std::uint16_t>(before.seen | must | (st == FrameStatus::Accepted ? kSeenOf[kIncomplete] : 0U));
  AUV_FUZZ_CHECK((after.seen & (before.seen | must)) == (before.seen | must) && (after.seen & ~may) == 0U,
                 "counters", "%s: seen went 0x%04x -> 0x%04x on a frame of status %u (must 0x%04x, may 0x%04x)",
                 who, static_cast<unsigned>(before.seen), static_cast<unsigned>(after.seen),
                 static_cast<unsigned>(st), static_cast<unsigned>(must), static_cast<unsigned>(may));
  if (took_repeated != nullptr) {
    AUV_FUZZ_CHECK(*took_repeated == repeated_sample, "window", "%s: takeRepeatedSample() %d, the model says %d",
                   who, static_cast<int>(*took_repeated), static_cast<int>(repeated_sample));
  }
  for (int i = 0; i < static_cast<int>(kCounterFields); ++i) {
    unsigned want_lo = b[i], want_hi = b[i];
    if (i == own) want_lo = want_hi = b[i] == 0xFFU ? 0xFFU : b[i] + 1U;
    if (i == kIncomplete && st == FrameStatus::Accepted && b[i] != 0xFFU) want_hi = b[i] + 1U;
    if (i == kRepeatedIndex && repeated_sample) want_lo = want_hi = b[i] == 0xFFU ? 0xFFU : b[i] + 1U;
    AUV_FUZZ_CHECK(a[i] >= want_lo && a[i] <= want_hi, "counters",
                   "%s: counter %d went %u -> %u on a frame of status %u", who, i, static_cast<unsigned>(b[i]),
                   static_cast<unsigned>(a[i]), static_cast<unsigned>(st));
  }
}

/// What a receiver is modelled with: the messages it handles, their E2E model states and (the
/// sensor receiver) its index window.
struct Handled {
  std::size_t first;  ///< kMessages index of the first message handled
  std::size_t count;
  std::uint8_t max_delta;
  ModelState state[proto::kThrusterFrameMax]{};
  bool window = false;
  std::uint16_t base = 0;
  std::uint16_t max_ahead = 0;
  std::uint8_t repeated_mask = 0;  ///< slots that repeated the base index under a fresh counter
  /// A frame of the slot passed E2E and was then dropped (OutOfRange, Stale) since its state was
  /// last committed: a verdict that then differs from the model is named no-trace.
  bool dropped[proto::kThrusterFrameMax]{};
  /// A no-trace finding was reported on the slot (only when AUV_FUZZ_IGNORE lists it): the model
  /// no longer knows the receiver's sequence, so the slot's verdicts go unchecked until the
  /// sequences are reset (a campaign then reports each such finding once, not its echoes).
  bool diverged[proto::kThrusterFrameMax]{};

  /// The slot of a frame the receiver must look at; false for NotHandled.
  bool slot(const CanFrame& f, std::size_t& s) const {
    if ((f.flags & (kCanFlagExtended | kCanFlagError)) != 0U) return false;
    for (std::size_t i = 0; i < count; ++i) {
      if (proto::kMessages[first + i].can_id == f.id) {
        s = i;
        return true;
      }
    }
    return false;
  }
  void resetSequences() {
    for (ModelState& m : state) m = ModelState{};
    for (bool& d : dropped) d = false;
    for (bool& d : diverged) d = false;
  }
  /// Notes a verdict that differs from the model after a dropped frame (see diverged).
  void note(std::size_t s, bool ok, bool was_dropped) {
    if (!ok && was_dropped) diverged[s] = true;
  }
  void commit(std::size_t s, const ModelState& seq) {
    state[s] = seq;
    dropped[s] = false;
  }
  void setWindow(std::uint16_t b, std::uint16_t ahead) {
    if (!window || b != base) repeated_mask = 0;
    window = true;
    base = b;
    max_ahead = ahead;
  }
};

struct Last {  ///< the last accepted frame of one slot
  bool have = false;
  std::uint16_t index = 0;
  std::int32_t a = 0, b = 0;
};

/// Runs the shared part of one push against the model: NotHandled; E2E checked on a copy of
/// the slot's state, committed only for a frame taken (Accepted or Mismatch), a Skipped one
/// (its candidate) and a Stale one of the window's base index with a fresh (not Initial)
/// counter; the range verdict; the index window (Stale, repeated_index); the counters.
/// Returns the receiver's status.
/// takeRepeatedSample() of the sensor receiver; false for the others, which have none.
bool tookRepeated(proto::SensorSampleAssembler& rx) { return rx.takeRepeatedSample(); }
template <class Rx>
bool tookRepeated(Rx&) {
  return false;
}

template <class Rx, class RangeOk>
FrameStatus pushChecked(Rx& rx, Handled& h, const CanFrame& f, RangeOk range_ok, const char* who, std::size_t& s) {
  const proto::ErrorCounters before = rx.counters();
  const FrameStatus got = rx.push(f);
  const bool took = tookRepeated(rx);
  if (!h.slot(f, s)) {
    checkCounters(before, rx.counters(), got, who, false, &took);
    AUV_FUZZ_CHECK(got == FrameStatus::NotHandled, "accepted-e2e",
                   "%s: id 0x%" PRIx32 " flags %u is not its message, status %u", who, f.id,
                   static_cast<unsigned>(f.flags), static_cast<unsigned>(got));
    return got;
  }
  if (h.diverged[s]) {
    checkCounters(before, rx.counters(), got, who);
    return got;
  }
  ModelState seq = h.state[s];
  const bool was_dropped = h.dropped[s];
  const char* const seq_oracle = was_dropped ? "no-trace" : "accepted-e2e";
  const char* const take_oracle = was_dropped ? "no-trace" : "range";
  const char* const window_oracle = was_dropped ? "no-trace" : "window";
  const e2e::Status e2e_status = modelCheck(proto::kMessages[h.first + s].data_id, h.max_delta, seq, f);
  const FrameStatus e2e_want = modelFrameStatus(e2e_status);
  if (e2e_want != FrameStatus::Accepted) {
    checkCounters(before, rx.counters(), got, who, false, &took);
    h.note(s, got == e2e_want, was_dropped);
    AUV_FUZZ_CHECK(got == e2e_want, seq_oracle, "%s: id 0x%" PRIx32 " got status %u, the E2E model says %u", who,
                   f.id, static_cast<unsigned>(got), static_cast<unsigned>(e2e_want));
    // A Skipped frame records the candidate but leaves last_counter: a sequence that a dropped
    // frame moved stays moved, so `dropped` stays too.
    if (e2e_want == FrameStatus::Skipped) h.state[s] = seq;
    return got;
  }
  if (!range_ok(s)) {
    checkCounters(before, rx.counters(), got, who, false, &took);
    h.note(s, got == FrameStatus::OutOfRange, was_dropped);
    AUV_FUZZ_CHECK(got == FrameStatus::OutOfRange, take_oracle, "%s: id 0x%" PRIx32 " with a field out of range got %u",
                   who, f.id, static_cast<unsigned>(got));
    h.dropped[s] = true;
    return got;
  }
  const std::uint16_t index = le::loadU16(&f.data[6]);
  const auto ahead = static_cast<std::uint16_t>(index - h.base);
  if (h.window && (ahead == 0U || ahead > h.max_ahead)) {
    bool repeated_sample = false;
    if (ahead == 0U && e2e_status != e2e::Status::Initial) {
      h.commit(s, seq);
      h.repeated_mask = static_cast<std::uint8_t>(h.repeated_mask | (1U << s));
      if (h.repeated_mask == (1U << h.count) - 1U) {
        repeated_sample = true;
        h.repeated_mask = 0;
      }
    } else {
      h.dropped[s] = true;
    }
    checkCounters(before, rx.counters(), got, who, repeated_sample, &took);
    h.note(s, got == FrameStatus::Stale, was_dropped);
    AUV_FUZZ_CHECK(got == FrameStatus::Stale, window_oracle,
                   "%s: id 0x%" PRIx32 " index %u outside the window %u + 1..%u got %u", who, f.id,
                   static_cast<unsigned>(index), static_cast<unsigned>(h.base), static_cast<unsigned>(h.max_ahead),
                   static_cast<unsigned>(got));
    return got;
  }
  checkCounters(before, rx.counters(), got, who, false, &took);
  h.note(s, got == FrameStatus::Accepted || got == FrameStatus::Mismatch, was_dropped);
  AUV_FUZZ_CHECK(got == FrameStatus::Accepted || got == FrameStatus::Mismatch, take_oracle,
                 "%s: id 0x%" PRIx32 " passing E2E, range and window got %u", who, f.id, static_cast<unsigned>(got));
  h.commit(s, seq);
  return got;
}

bool inRange(std::int64_t v, std::int64_t lo, std::int64_t hi) { return v >= lo && v <= hi; }

void fuzzSensor(Input& in, std::uint8_t max_delta) {
  proto::SensorSampleAssembler rx(max_delta);
  Handled h{static_cast<std::size_t>(proto::Message::NavPosX), proto::kNavFrameCount, max_delta};
  Last last[proto::kNavFrameCount];
  while (!in.empty()) {
    const std::uint8_t op = static_cast<std::uint8_t>(in.u8() % fuzz::kDecoderOpModulo);
    if (op >= fuzz::kDecoderResetOp) {
      const proto::ErrorCounters before = rx.counters();
      if (op == fuzz::kDecoderResetOp) {
        rx.reset();
        h.resetSequences();
      } else if (op == fuzz::kDecoderResetSequencesOp) {
        rx.resetSequences();
        h.resetSequences();
      } else if (op == fuzz::kDecoderSetWindowOp) {
        const std::uint16_t base = in.u16();
        const std::uint16_t max_ahead = in.u16();
        rx.setIndexWindow(base, max_ahead);
        h.setWindow(base, max_ahead);
      } else {
        rx.clearIndexWindow();
        h.window = false;
      }
      checkCounters(before, rx.counters(), FrameStatus::NotHandled, "sensor reset/window");
      continue;
    }
    const CanFrame f = fuzz::readFrame(in);
    const std::int32_t a = le::loadI32(&f.data[2]);
    const std::int16_t th = le::loadI16(&f.data[2]), ps = le::loadI16(&f.data[4]);
    auto range_ok = [&](std::size_t s) {
      switch (s) {
        case 0:
        case 1: return a >= -proto::kPositionRawMax;
        case 2: return inRange(a, proto::kDepthRawMin, proto::kDepthRawMax);
        default: return inRange(th, -proto::kPitchRawMax, proto::kPitchRawMax) &&
                        inRange(ps, -proto::kHeadingRawMax, proto::kHeadingRawMax);
      }
    };
    std::size_t s = 0;
    const FrameStatus got = pushChecked(rx, h, f, range_ok, "sensor", s);
    if (got == FrameStatus::Accepted) {
      last[s] = Last{true, le::loadU16(&f.data[6]), s == 3 ? th : a, ps};
    }
    proto::NavSampleRaw out;
    if (!rx.popSample(out)) continue;
    AUV_FUZZ_CHECK(got == FrameStatus::Accepted, "completed-fields", "sensor: a sample completed on a frame of status %u",
                   static_cast<unsigned>(got));
    AUV_FUZZ_CHECK(out.x >= -proto::kPositionRawMax && out.y >= -proto::kPositionRawMax &&
                       inRange(out.z, proto::kDepthRawMin, proto::kDepthRawMax) &&
                       inRange(out.theta, -proto::kPitchRawMax, proto::kPitchRawMax) &&
                       inRange(out.psi, -proto::kHeadingRawMax, proto::kHeadingRawMax),
                   "range", "sensor: completed sample %u out of range: x %" PRId32 " y %" PRId32 " z %" PRId32 " theta %d psi %d",
                   static_cast<unsigned>(out.sample_index), out.x, out.y, out.z, out.theta, out.psi);
    bool same = true;
    for (const Last& l : last) same = same && l.have && l.index == out.sample_index;
    same = same && out.x == last[0].a && out.y == last[1].a && out.z == last[2].a && out.theta == last[3].a &&
           out.psi == last[3].b;
    AUV_FUZZ_CHECK(same, "completed-fields",
                   "sensor: sample %u (x %" PRId32 " y %" PRId32 " z %" PRId32 " theta %d psi %d) is not the last "
                   "accepted frames (indices %u %u %u %u)",
                   static_cast<unsigned>(out.sample_index), out.x, out.y, out.z, out.theta, out.psi,
                   static_cast<unsigned>(last[0].index), static_cast<unsigned>(last[1].index),
                   static_cast<unsigned>(last[2].index), static_cast<unsigned>(last[3].index));
  }
}

void fuzzThruster(Input& in, std::uint8_t max_delta, std::uint8_t thrusters) {
  proto::ThrusterCommandAssembler rx(thrusters, max_delta);
  // The contract: thruster_count 1..8, 0 taken as 1 and above 8 as 8 (protocol.hpp).
  const std::size_t count = thrusters == 0U ? 1U : (thrusters > proto::kMaxThrusters ? proto::kMaxThrusters : thrusters);
  Handled h{static_cast<std::size_t>(proto::Message::ThrCmd01), (count + 1U) / 2U, max_delta};
  Last last[proto::kThrusterFrameMax];
  while (!in.empty()) {
    if (in.u8() % fuzz::kDecoderOpModulo >= fuzz::kDecoderResetOp) {
      const proto::ErrorCounters before = rx.counters();
      rx.reset();
      h.resetSequences();
      checkCounters(before, rx.counters(), FrameStatus::NotHandled, "thruster reset");
      continue;
    }
    const CanFrame f = fuzz::readFrame(in);
    const std::int16_t a = le::loadI16(&f.data[2]), b = le::loadI16(&f.data[4]);
    auto range_ok = [&](std::size_t) {
      return inRange(a, proto::kThrusterRawMin, proto::kThrusterRawMax) &&
             inRange(b, proto::kThrusterRawMin, proto::kThrusterRawMax);
    };
    std::size_t s = 0;
    const FrameStatus got = pushChecked(rx, h, f, range_ok, "thruster", s);
    if (got == FrameStatus::Accepted) last[s] = Last{true, le::loadU16(&f.data[6]), a, b};
    proto::ThrusterCommandRaw out;
    if (!rx.popCommand(out)) continue;
    AUV_FUZZ_CHECK(got == FrameStatus::Accepted, "completed-fields",
                   "thruster: a command set completed on a frame of status %u", static_cast<unsigned>(got));
    AUV_FUZZ_CHECK(out.count == count, "completed-fields", "thruster: command set of %u thrusters, configured %zu",
                   static_cast<unsigned>(out.count), count);
    for (std::size_t t = 0; t < proto::kMaxThrusters; ++t) {
      const Last& l = last[t / 2U < h.count ? t / 2U : 0U];
      const std::int32_t want = t >= count ? 0 : (t % 2U == 0U ? l.a : l.b);
      AUV_FUZZ_CHECK(inRange(out.cmd[t], proto::kThrusterRawMin, proto::kThrusterRawMax), "range",
                     "thruster: command %zu = %d out of range", t, out.cmd[t]);
      AUV_FUZZ_CHECK(out.cmd[t] == want && (t >= count || (l.have && l.index == out.sample_index)),
                     "completed-fields", "thruster: set %u command %zu = %d, the last accepted frame gave %" PRId32 " (index %u)",
                     static_cast<unsigned>(out.sample_index), t, out.cmd[t], want, static_cast<unsigned>(l.index));
    }
  }
}

void fuzzStatus(Input& in, std::uint8_t max_delta) {
  proto::StatusReceiver rx(max_delta);
  Handled h{static_cast<std::size_t>(proto::Message::CtrlStatus), 2U, max_delta};
  while (!in.empty()) {
    if (in.u8() % fuzz::kDecoderOpModulo >= fuzz::kDecoderResetOp) {
      const proto::ErrorCounters before = rx.counters();
      rx.reset();
      h.resetSequences();
      checkCounters(before, rx.counters(), FrameStatus::NotHandled, "status reset");
      continue;
    }
    const CanFrame f = fuzz::readFrame(in);
    auto range_ok = [&](std::size_t s) { return s == 1U || (f.data[2] & 0x0FU) <= proto::kModeMax; };
    std::size_t s = 0;
    const FrameStatus got = pushChecked(rx, h, f, range_ok, "status", s);
    proto::ControllerStatus st;
    const bool have_status = rx.popStatus(st);
    proto::ErrorCounters ec;
    const bool have_errors = rx.popErrors(ec);
    AUV_FUZZ_CHECK((have_status || have_errors) == (got == FrameStatus::Accepted) && !(have_status && have_errors),
                   "completed-fields", "status: push gave %u, popStatus %d, popErrors %d", static_cast<unsigned>(got),
                   have_status ? 1 : 0, have_errors ? 1 : 0);
    if (have_status) {
      AUV_FUZZ_CHECK(s == 0U && static_cast<std::uint8_t>(st.mode) == (f.data[2] & 0x0FU) &&
                         static_cast<std::uint8_t>(st.mode) <= proto::kModeMax &&
                         st.faults == (le::loadU16(&f.data[3]) & proto::fault::kDefinedMask) &&
                         st.sample_index == le::loadU16(&f.data[5]) && st.sample_age == f.data[7],
                     "completed-fields", "status: decoded mode %u faults 0x%04x index %u age %u from the frame's bytes",
                     static_cast<unsigned>(st.mode), static_cast<unsigned>(st.faults),
                     static_cast<unsigned>(st.sample_index), static_cast<unsigned>(st.sample_age));
    }
    if (have_errors) {
      const std::uint8_t want[kCtrlErrorsFields] = {f.data[2], f.data[3], f.data[4], f.data[5], f.data[6], f.data[7]};
      std::uint8_t gotc[kCounterFields];
      counterArray(ec, gotc);
      AUV_FUZZ_CHECK(s == 1U && std::memcmp(want, gotc, kCtrlErrorsFields) == 0, "completed-fields",
                     "status: CtrlErrors decoded differently from its bytes");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  const std::uint8_t which = static_cast<std::uint8_t>(in.u8() % fuzz::kDecoderCount);
  const std::uint8_t max_delta = in.u8();
  const std::uint8_t thrusters = in.u8();
  switch (which) {
    case 0: fuzzSensor(in, max_delta); break;
    case 1: fuzzThruster(in, max_delta, thrusters); break;
    case 2: fuzzStatus(in, max_delta); break;
    default: fuzzE2e(in); break;
  }
  return 0;
}
