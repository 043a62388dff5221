// SPDX-License-Identifier: Apache-2.0
// The controller's parameter server: answers ParamReq frames (auv/core/param_protocol.hpp) from
// the table in parameters.hpp, stages sets, and applies a committed set in one call the control
// task makes between two steps, so that a step never sees half of a set.
//
// Contract with the control task (the caller):
//   * onFrame(frame, in_force, armed, now_us, ack): every received frame (other ids are ignored,
//     false). Never writes the configuration. Returns true when ack holds a ParamAck to send now.
//   * applyPending(cfg, armed, ack): between two steps, e.g. right before the step of a fresh
//     sample. If a commit is waiting, it checks the whole set again against cfg and armed (the
//     state may have changed since the Commit frame), then writes every staged value into cfg or
//     none, and fills ack (Ok with the number applied, or the reason and the id at fault). The
//     result's `changed` (param_change bits) says what the task must rebuild from cfg.
//   * armed: the task's own arming state; the table's ArmedRule says what it refuses.
//
// Protocol, per request (docs/parameters.md):
//   Get id        -> value in force (Ok, OkInexact when binary32 cannot carry it exactly)
//   Set id value  -> checked (range, scalar, armed rule) and staged, replacing an earlier Set of
//                    the same id; the ack carries the value as the scalar will hold it
//   List index    -> the id at that index and its value in force
//   Commit count  -> count must equal the number of distinct ids staged (a lost Set is caught);
//                    the set is checked as a whole (the freshness rules, the armed rules) and
//                    waits for applyPending(); its ack is sent from there, once it is in force.
//                    A refused Commit discards the staged sets.
//   Abort         -> discards the staged sets
// While a commit waits, Set, Commit and Abort are Busy; Get and List are answered.
//
// No heap, no exceptions; every call is O(kParamCount).
#pragma once

#include <cstddef>
#include <cstdint>

#include "auv/app/parameters.hpp"

namespace auv::app {

struct ParamServerCounters {
  std::uint32_t requests = 0;   ///< frames accepted by the E2E check
  std::uint32_t refused = 0;    ///< acks with a reason other than Ok / OkInexact
  std::uint32_t commits = 0;    ///< sets applied
};

struct ParamApplyResult {
  bool ack = false;          ///< ack holds the commit's answer: send it
  std::uint8_t changed = 0;  ///< param_change bits of the parameters written (0: nothing written)
  std::uint8_t applied = 0;  ///< parameters written
};

template <class T>
class ParamServer {
 public:
  ParamServer() noexcept { reset(); }

  /// Forgets the staged sets, a waiting commit and the request sequence; keeps the counters.
  void reset() noexcept {
    staged_count_ = 0;
    pending_ = false;
    have_request_ = false;
    decoder_.resetSequence();
  }

  bool onFrame(const CanFrame& frame, const TaskConfig<T>& in_force, bool armed, std::uint64_t now_us,
               CanFrame& ack) noexcept {
    if (frame.id != proto::kParamReqCanId) return false;
    if (have_request_ && now_us - last_request_us_ > ParamDefaults::kRequestIdleResetUs) {
      decoder_.resetSequence();
    }
    proto::ParamRequest req;
    if (decoder_.push(frame, req) != proto::FrameStatus::Accepted) return false;
    have_request_ = true;
    last_request_us_ = now_us;
    ++counters_.requests;
    proto::ParamAck a;
    if (!handle(req, in_force, armed, a)) return false;
    send(a, ack);
    return true;
  }

  ParamApplyResult applyPending(TaskConfig<T>& cfg, bool armed, CanFrame& ack) noexcept {
    ParamApplyResult r;
    if (!pending_) return r;
    pending_ = false;
    r.ack = true;
    proto::ParamAck a;
    if (!checkSet(cfg, armed, a)) {
      staged_count_ = 0;
      send(a, ack);
      return r;
    }
    for (std::size_t i = 0; i < staged_count_; ++i) {
      const ParamInfo& p = kParams[staged_[i].index];
      writeParam(cfg, p, staged_[i].value);
      r.changed = static_cast<std::uint8_t>(r.changed | changeOf(p));
    }
    r.applied = static_cast<std::uint8_t>(staged_count_);
    a.reason = proto::ParamReason::Ok;
    a.key = static_cast<std::uint16_t>(staged_count_);
    a.value_bits = 0;
    staged_count_ = 0;
    ++counters_.commits;
    send(a, ack);
    return r;
  }

  [[nodiscard]] bool commitPending() const noexcept { return pending_; }
  [[nodiscard]] std::size_t stagedCount() const noexcept { return staged_count_; }
  [[nodiscard]] const ParamServerCounters& counters() const noexcept { return counters_; }
  /// E2E errors of the request frames.
  [[nodiscard]] const proto::ErrorCounters& frameErrors() const noexcept { return decoder_.counters(); }

 private:
  struct Staged {
    std::uint16_t index = 0;  ///< into kParams
    ParamValue<T> value{};
  };

  /// Fills a; false when the request is answered later (a commit waiting for applyPending()).
  bool handle(const proto::ParamRequest& req, const TaskConfig<T>& in_force, bool armed, proto::ParamAck& a) {
    using proto::ParamOp;
    using proto::ParamReason;
    a.key = req.key;
    a.value_bits = 0;
    if (req.op > proto::kParamOpMax) {
      a.reason = ParamReason::BadRequest;
      return true;
    }
    switch (static_cast<ParamOp>(req.op)) {
      case ParamOp::Get:
      case ParamOp::List: {
        const bool by_index = static_cast<ParamOp>(req.op) == ParamOp::List;
        const std::size_t i = by_index ? (req.key < kParamCount ? req.key : kParamCount) : paramIndex(req.key);
        if (i >= kParamCount) {
          a.reason = ParamReason::UnknownId;
          if (by_index) a.key = static_cast<std::uint16_t>(kParamCount);
          return true;
        }
        a.key = kParams[i].id;
        inForce(in_force, i, a);
        return true;
      }
      case ParamOp::Set:
        stage(req, in_force, armed, a);
        return true;
      case ParamOp::Commit:
        return commit(req, in_force, armed, a);
      case ParamOp::Abort:
        if (pending_) {
          a.reason = ParamReason::Busy;
          return true;
        }
        a.reason = ParamReason::Ok;
        a.key = static_cast<std::uint16_t>(staged_count_);
        staged_count_ = 0;
        return true;
    }
    a.reason = ParamReason::BadRequest;
    return true;
  }

  void inForce(const TaskConfig<T>& cfg, std::size_t i, proto::ParamAck& a) const {
    proto::WireStatus st = proto::WireStatus::Exact;
    a.value_bits = paramToWire(kParams[i], readParam(cfg, kParams[i]), st);
    a.reason = st == proto::WireStatus::Exact ? proto::ParamReason::Ok : proto::ParamReason::OkInexact;
  }

  void stage(const proto::ParamRequest& req, const TaskConfig<T>& in_force, bool armed, proto::ParamAck& a) {
    using proto::ParamReason;
    const std::size_t i = paramIndex(req.key);
    if (i >= kParamCount) {
      a.reason = ParamReason::UnknownId;
      return;
    }
    if (pending_) {
      inForce(in_force, i, a);
      a.reason = ParamReason::Busy;
      return;
    }
    const ParamInfo& p = kParams[i];
    ParamValue<T> v;
    ParamReason r = paramFromWire(p, req.value_bits, v);
    if (r == ParamReason::Ok && armed) r = armedCheck(p, readParam(in_force, p), v);
    if (r != ParamReason::Ok) {
      inForce(in_force, i, a);  // the value stays what it is
      a.reason = r;
      return;
    }
    std::size_t slot = 0;
    while (slot < staged_count_ && staged_[slot].index != i) ++slot;
    if (slot == staged_count_) ++staged_count_;  // room: at most one slot per parameter
    staged_[slot].index = static_cast<std::uint16_t>(i);
    staged_[slot].value = v;
    proto::WireStatus st = proto::WireStatus::Exact;
    a.value_bits = paramToWire(p, v, st);
    a.reason = st == proto::WireStatus::Exact ? ParamReason::Ok : ParamReason::OkInexact;
  }

  bool commit(const proto::ParamRequest& req, const TaskConfig<T>& in_force, bool armed, proto::ParamAck& a) {
    using proto::ParamReason;
    if (pending_) {
      a.reason = ParamReason::Busy;
      return true;
    }
    if (req.key != staged_count_) {
      a.reason = ParamReason::CountMismatch;
      a.key = static_cast<std::uint16_t>(staged_count_);
      staged_count_ = 0;
      return true;
    }
    if (staged_count_ == 0U) {
      a.reason = ParamReason::Ok;
      return true;
    }
    if (!checkSet(in_force, armed, a)) {
      staged_count_ = 0;
      return true;
    }
    pending_ = true;
    return false;
  }

  /// The staged set as a whole against cfg: the armed rules and the rules between parameters.
  /// False with a filled (reason, key = id at fault, value = its staged value).
  bool checkSet(const TaskConfig<T>& cfg, bool armed, proto::ParamAck& a) const {
    FreshnessConfig f = freshnessOf(cfg);
    std::size_t fresh_slot = kParamCount;
    for (std::size_t s = 0; s < staged_count_; ++s) {
      const ParamInfo& p = kParams[staged_[s].index];
      const ParamValue<T>& v = staged_[s].value;
      proto::ParamReason r = armed ? armedCheck(p, readParam(cfg, p), v) : proto::ParamReason::Ok;
      if (r != proto::ParamReason::Ok) {
        refuse(r, s, a);
        return false;
      }
      switch (p.field) {
        case ParamField::kSensorTimeout: f.timeout_periods = v.count; break;
        case ParamField::kMaxLatency: f.max_latency_periods = v.count; break;
        case ParamField::kRestartConfirm: f.restart_confirm_samples = v.count; break;
        case ParamField::kCoastMax: f.coast_max_periods = v.count; break;
        default: continue;
      }
      if (fresh_slot == kParamCount) fresh_slot = s;
    }
    if (fresh_slot != kParamCount && validate(f) != FreshnessError::kOk) {
      refuse(proto::ParamReason::Inconsistent, fresh_slot, a);
      return false;
    }
    return true;
  }

  void refuse(proto::ParamReason r, std::size_t slot, proto::ParamAck& a) const {
    const ParamInfo& p = kParams[staged_[slot].index];
    proto::WireStatus st = proto::WireStatus::Exact;
    a.reason = r;
    a.key = p.id;
    a.value_bits = paramToWire(p, staged_[slot].value, st);
  }

  /// The armed rule of p for a change from old to v.
  static proto::ParamReason armedCheck(const ParamInfo& p, const ParamValue<T>& old, const ParamValue<T>& v) {
    switch (p.armed) {
      case ArmedRule::kAllowed:
        return proto::ParamReason::Ok;
      case ArmedRule::kRefused:
        return proto::ParamReason::RefusedArmed;
      case ArmedRule::kBoundedStep:
        break;
    }
    constexpr T kFraction = Math<T>::fromDouble(ParamDefaults::kArmedGainStepFraction);
    const T step = Math<T>::abs(v.real - old.real);
    return Math<T>::abs(old.real) * kFraction < step ? proto::ParamReason::ArmedStepTooLarge
                                                     : proto::ParamReason::Ok;
  }

  void send(const proto::ParamAck& a, CanFrame& ack) {
    if (!proto::paramOk(a.reason)) ++counters_.refused;
    encoder_.encode(a, ack);
  }

  proto::ParamRequestDecoder decoder_;
  proto::ParamAckEncoder encoder_;
  Staged staged_[kParamCount]{};
  std::size_t staged_count_ = 0;
  bool pending_ = false;
  bool have_request_ = false;
  std::uint64_t last_request_us_ = 0;
  ParamServerCounters counters_{};
};

}  // namespace auv::app
