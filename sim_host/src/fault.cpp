// SPDX-License-Identifier: Apache-2.0
// The fault injector (auv/sim/fault.hpp). Each fault is a stage of a pipeline applied to the
// frames of one period; its window, selection counter and random stream are its own.
#include "auv/sim/fault.hpp"

#include <algorithm>
#include <cmath>

#include "auv/core/e2e.hpp"
#include "auv/core/protocol.hpp"

namespace auv::sim {
namespace {

// Each direction's four consecutive ids: NavPosX..NavAtt, ThrCmd01..ThrCmd67.
constexpr std::uint32_t kIdsPerDirection = 4U;

std::uint32_t firstId(FaultDirection d) {
  return proto::info(d == FaultDirection::kNav ? proto::Message::NavPosX : proto::Message::ThrCmd01).can_id;
}

std::uint64_t toUs(double s) {
  // The default end (1e300 s, "never") saturates instead of overflowing.
  if (s > kMaxFaultTimeS) return ~0ULL;
  return static_cast<std::uint64_t>(std::llround(s * 1e6));
}

}  // namespace

bool inFaultDirection(FaultDirection d, const CanFrame& f) {
  return isStandardDataFrame(f) && f.id >= firstId(d) && f.id < firstId(d) + kIdsPerDirection;
}

FaultInjector::FaultInjector(const FaultPlan& plan, std::uint64_t period_us) : period_us_(period_us) {
  all_.reserve(plan.faults.size());
  for (const FaultSpec& s : plan.faults) {
    // One stream per fault: seed and fault number through seed_seq (fixed by the standard).
    std::seed_seq seq{static_cast<std::uint32_t>(plan.seed & 0xFFFFFFFFU),
                      static_cast<std::uint32_t>(plan.seed >> 32U), static_cast<std::uint32_t>(s.number)};
    all_.push_back(Active{s, toUs(s.start_s), toUs(s.end_s), std::mt19937_64(seq), 0, {}});
    first_start_us_ = std::min(first_start_us_, all_.back().start_us);
    last_end_us_ = std::max(last_end_us_, all_.back().end_us);
    if (s.kind == FaultKind::kReplay)
      history_periods_ = std::max(history_periods_, static_cast<std::size_t>(s.periods));
  }
  for (Active& a : all_) dir_[static_cast<std::size_t>(a.spec.direction)].faults.push_back(&a);
}

double FaultInjector::uniform(Active& a) {
  // 53 random bits: the same value on every platform (std::uniform_real_distribution is not
  // specified bit for bit).
  return static_cast<double>(a.rng() >> 11U) * 0x1.0p-53;
}

bool FaultInjector::selected(Active& a) {
  ++a.candidates;
  if (a.candidates % static_cast<std::uint64_t>(a.spec.every) != 0) return false;
  if (a.spec.probability >= 1) return true;
  return uniform(a) < a.spec.probability;
}

bool FaultInjector::matches(const Active& a, const CanFrame& f) {
  return inFaultDirection(a.spec.direction, f) && (a.spec.can_id == 0 || f.id == a.spec.can_id);
}

bool FaultInjector::hasFreeze(FaultDirection d) const {
  for (const Active* a : dir_[static_cast<std::size_t>(d)].faults)
    if (a->spec.kind == FaultKind::kFreeze) return true;
  return false;
}

bool FaultInjector::freezeActive(FaultDirection d, std::uint64_t now_us) const {
  for (const Active* a : dir_[static_cast<std::size_t>(d)].faults)
    if (a->spec.kind == FaultKind::kFreeze && inWindow(*a, now_us)) return true;
  return false;
}

void FaultInjector::applyOne(Active& a, Direction& d, std::uint64_t now_us, std::vector<CanFrame>& frames) {
  const FaultSpec& s = a.spec;
  switch (s.kind) {
    case FaultKind::kDrop: {
      if (s.unit == FaultUnit::kSample) {
        const bool any = std::any_of(frames.begin(), frames.end(), [&](const CanFrame& f) { return matches(a, f); });
        if (!any || !selected(a)) return;
        const auto n0 = frames.size();
        frames.erase(std::remove_if(frames.begin(), frames.end(), [&](const CanFrame& f) { return matches(a, f); }),
                     frames.end());
        d.stats.dropped += n0 - frames.size();
        return;
      }
      std::vector<CanFrame> kept;
      for (const CanFrame& f : frames) {
        if (matches(a, f) && selected(a)) {
          ++d.stats.dropped;
        } else {
          kept.push_back(f);
        }
      }
      frames.swap(kept);
      return;
    }
    case FaultKind::kDelay: {
      std::vector<CanFrame> kept;
      for (const CanFrame& f : frames) {
        if (!matches(a, f)) {
          kept.push_back(f);
          continue;
        }
        const std::uint64_t due = now_us + static_cast<std::uint64_t>(s.periods) * period_us_;
        // After every frame due no later: frames due together arrive in sending order.
        const auto at = std::find_if(d.pending.begin(), d.pending.end(), [&](const Pending& p) { return p.due_us > due; });
        d.pending.insert(at, Pending{due, f});
        ++d.stats.delayed;
      }
      frames.swap(kept);
      return;
    }
    case FaultKind::kFreeze:
      for (CanFrame& f : frames) {
        if (!matches(a, f) || f.len != e2e::kProtectedLen) continue;
        const auto it = a.last_before.find(f.id);
        if (it == a.last_before.end()) continue;  // nothing sent before the window: nothing to repeat
        CanFrame g = f;  // the sender's fresh counter (byte 1) stays
        if (s.freeze != FreezePart::kData) std::copy(it->second.data + 6, it->second.data + 8, g.data + 6);
        if (s.freeze != FreezePart::kIndex) std::copy(it->second.data + 2, it->second.data + 6, g.data + 2);
        proto::Message m{};
        (void)proto::messageForId(g.id, m);  // inFaultDirection(): one of ours
        g.data[0] = e2e::frameCrc(proto::info(m).data_id, g);
        if (!std::equal(g.data, g.data + 8, f.data)) ++d.stats.altered;
        f = g;
        d.frozen_sent.emplace(le::loadU16(&f.data[6]), now_us);
      }
      return;
    case FaultKind::kDuplicate: {
      std::vector<CanFrame> out;
      for (const CanFrame& f : frames) {
        out.push_back(f);
        if (matches(a, f) && selected(a)) {
          out.push_back(f);
          ++d.stats.added;
        }
      }
      frames.swap(out);
      return;
    }
    case FaultKind::kReorder: {
      std::vector<std::size_t> at;
      for (std::size_t i = 0; i < frames.size(); ++i)
        if (matches(a, frames[i])) at.push_back(i);
      if (at.size() < 2 || !selected(a)) return;
      for (std::size_t i = 0, j = at.size() - 1; i < j; ++i, --j) std::swap(frames[at[i]], frames[at[j]]);
      return;
    }
    case FaultKind::kBitFlip:
      for (CanFrame& f : frames) {
        if (!matches(a, f) || f.len == 0 || !selected(a)) continue;
        const std::uint64_t bit = a.rng() % (static_cast<std::uint64_t>(f.len) * 8U);
        f.data[bit / 8U] = static_cast<std::uint8_t>(f.data[bit / 8U] ^ (1U << (bit % 8U)));
        ++d.stats.altered;
      }
      return;
    case FaultKind::kReplay: {
      const std::uint64_t age = static_cast<std::uint64_t>(s.periods) * period_us_;
      if (now_us < age) return;
      for (const auto& h : d.history) {
        if (h.first != now_us - age) continue;
        for (const CanFrame& f : h.second) {
          if (!matches(a, f)) continue;
          frames.push_back(f);
          ++d.stats.added;
        }
      }
      return;
    }
    case FaultKind::kGarbage: {
      if (!selected(a)) return;
      for (int i = 0; i < s.count; ++i) {
        CanFrame g;
        g.id = s.can_id != 0 ? s.can_id
                             : firstId(s.direction) + static_cast<std::uint32_t>(a.rng() % kIdsPerDirection);
        g.len = 8;
        const std::uint64_t r = a.rng();
        for (std::size_t b = 0; b < 8; ++b) g.data[b] = static_cast<std::uint8_t>(r >> (8U * b));
        frames.push_back(g);
        ++d.stats.added;
      }
      return;
    }
    case FaultKind::kOutage:
      return;  // applied to everything that would arrive, in apply()
  }
}

void FaultInjector::apply(FaultDirection dir, std::uint64_t now_us, const CanFrame* in, std::size_t n,
                          std::vector<CanFrame>& out) {
  Direction& d = dir_[static_cast<std::size_t>(dir)];
  d.stats.frames_in += n;
  std::vector<CanFrame> frames(in, in + n);
  if (history_periods_ > 0) {
    d.history.emplace_back(now_us, frames);
    while (d.history.size() > history_periods_ + 1) d.history.pop_front();
  }
  for (Active* a : d.faults) {
    if (a->spec.kind == FaultKind::kFreeze && now_us < a->start_us) {
      for (const CanFrame& f : frames)
        if (matches(*a, f) && f.len == e2e::kProtectedLen) a->last_before[f.id] = f;
    }
    if (inWindow(*a, now_us)) applyOne(*a, d, now_us, frames);
  }
  std::vector<CanFrame> arriving;
  while (!d.pending.empty() && d.pending.front().due_us <= now_us) {
    arriving.push_back(d.pending.front().frame);
    d.pending.pop_front();
  }
  arriving.insert(arriving.end(), frames.begin(), frames.end());
  for (Active* a : d.faults) {
    if (a->spec.kind != FaultKind::kOutage || !inWindow(*a, now_us)) continue;
    const auto n0 = arriving.size();
    arriving.erase(std::remove_if(arriving.begin(), arriving.end(), [&](const CanFrame& f) { return matches(*a, f); }),
                   arriving.end());
    d.stats.dropped += n0 - arriving.size();
  }
  d.stats.frames_out += arriving.size();
  out.insert(out.end(), arriving.begin(), arriving.end());
}

}  // namespace auv::sim
