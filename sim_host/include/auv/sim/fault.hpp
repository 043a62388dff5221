// SPDX-License-Identifier: Apache-2.0
// Fault injection between the bus nodes of a simulated run (docs/faults.md): a frame filter that
// the run loop calls once per control period and per direction, with the frames the sender put
// on the bus in that period; it returns the frames that reach the receiver in that period.
//
//   nav direction: navigation node -> controller, ids NavPosX..NavAtt (0x100..0x103)
//   cmd direction: controller -> ESC / plant,     ids ThrCmd01..ThrCmd67 (0x120..0x123)
//
// A plan is a list of faults (scenario keys fault.<n>.*), applied in the order of their
// numbers, each only to the frames of its direction and message sent at a period time in its
// window [start_s, end_s). Other frames (status, error counters, foreign ids) are never passed
// to the filter. Times are whole microseconds (the scenario's seconds rounded), so a window
// holds exactly the periods k with start <= k * period < end.
//
// Randomness: every fault draws from its own std::mt19937_64, seeded from fault.seed and the
// fault's number, and only for frames it applies to; a run is scenario + seed, reproducible bit
// for bit, and adding a fault does not change the draws of another.
//
// Host-only (std::vector, std::string).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "auv/core/can_frame.hpp"

namespace auv::sim {

enum class FaultKind : std::uint8_t {
  kDrop,       ///< selected frames (or whole samples) are lost
  kDelay,      ///< every frame sent in the window arrives `periods` periods later
  kFreeze,     ///< a stuck sender: index and/or data of the last sample before the window,
               ///< with the sender's fresh E2E counter and a correct CRC
  kDuplicate,  ///< selected frames arrive twice, back to back
  kReorder,    ///< the frames of a selected sample arrive in reverse order
  kBitFlip,    ///< one random bit of a selected frame is inverted (CRC left as it was)
  kReplay,     ///< the frames of the sample sent `periods` periods ago, as captured, are sent
               ///< again after this period's frames
  kOutage,     ///< nothing of the message passes (delayed and injected frames included)
  kGarbage,    ///< `count` random 8-byte frames on the message's ids per period
};

enum class FaultDirection : std::uint8_t { kNav = 0, kCmd = 1 };
inline constexpr std::size_t kFaultDirections = 2;

enum class FreezePart : std::uint8_t { kIndex, kData, kBoth };
enum class FaultUnit : std::uint8_t { kFrame, kSample };

/// One fault: fault.<number>.* keys. Defaults apply to keys a scenario leaves out.
struct FaultSpec {
  int number = 0;  ///< n of fault.<n>.*
  int line = 0;    ///< scenario line of its kind key (for errors across keys)
  unsigned keys_set = 0;  ///< which parameter keys the scenario gave (parser bookkeeping)
  bool has_kind = false;
  FaultKind kind = FaultKind::kDrop;
  FaultDirection direction = FaultDirection::kNav;
  bool has_direction = false;
  /// CAN id it applies to; 0 = every id of the direction ("all").
  std::uint32_t can_id = 0;
  double start_s = 0;
  double end_s = 1e300;  ///< to the end of the run
  /// delay / replay: periods (1..kMaxFaultPeriods).
  int periods = 1;
  /// drop, duplicate, bitflip, reorder, garbage: every k-th candidate frame (unit frame), sample
  /// (unit sample) or period (garbage), counted from the first in the window (1: each one).
  int every = 1;
  /// then taken with this probability (1: always; no random draw).
  double probability = 1;
  FaultUnit unit = FaultUnit::kFrame;
  FreezePart freeze = FreezePart::kBoth;
  int count = 1;  ///< garbage frames per period (1..kMaxGarbageFrames)
};

/// Bounds of the numeric keys (each the documented limit in docs/faults.md).
inline constexpr int kMaxFaults = 64;           ///< fault numbers 1..64
inline constexpr int kMaxFaultPeriods = 1000;   ///< delay / replay age
inline constexpr int kMaxGarbageFrames = 16;    ///< per period (the in-memory bus holds 64)
inline constexpr int kMaxFaultEvery = 1000000;  ///< fault.<n>.every
inline constexpr double kMaxFaultTimeS = 1e9;   ///< window bounds (the default end is "never")
inline constexpr std::uint64_t kDefaultFaultSeed = 1;

struct FaultPlan {
  std::vector<FaultSpec> faults;  ///< ordered by number after finishFaultPlan()
  std::uint64_t seed = kDefaultFaultSeed;
  int seed_line = 0;
  /// expect.<name> = value: the catalogue checker's assertions (tests/faults/check_faults.py);
  /// the simulator only keeps them.
  std::map<std::string, double> expectations;
  bool empty() const { return faults.empty(); }
};

/// True for the keys this module parses: fault.* and expect.*.
bool isFaultKey(const std::string& key);

/// Applies one key. False with `error` naming the key (the caller adds file and line).
bool parseFaultKey(const std::string& key, const std::string& value, int line, FaultPlan& plan,
                   std::string& error);

/// Checks across the keys of each fault (kind given, window not empty, message of the
/// direction, keys that the kind does not use left out) and sorts by number. False with `error`
/// and `line` (the fault's kind line) on the first problem.
bool finishFaultPlan(FaultPlan& plan, std::string& error, int& line);

const char* faultKindName(FaultKind k);

/// What the injector did, per direction, over the run.
struct FaultStats {
  std::uint64_t frames_in = 0;   ///< frames the sender sent
  std::uint64_t frames_out = 0;  ///< frames that reached the receiver
  std::uint64_t dropped = 0;     ///< by drop and outage
  std::uint64_t altered = 0;     ///< by freeze and bit flips
  std::uint64_t added = 0;       ///< by duplicate, replay and garbage
  std::uint64_t delayed = 0;
};

class FaultInjector {
 public:
  /// plan must have passed finishFaultPlan(); period_us > 0.
  FaultInjector(const FaultPlan& plan, std::uint64_t period_us);
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  /// One period of one direction: `in` are the frames the sender sent at now_us (a period
  /// time; one sample, possibly none), in sending order; `out` receives (appended) what arrives
  /// in this period: first the delayed frames now due, then this period's frames after the
  /// faults, in order. Call it every period for both directions, with increasing now_us, also
  /// when nothing was sent (delayed frames fall due). Frames of other ids pass unchanged.
  void apply(FaultDirection d, std::uint64_t now_us, const CanFrame* in, std::size_t n,
             std::vector<CanFrame>& out);

  const FaultStats& stats(FaultDirection d) const { return dir_[static_cast<std::size_t>(d)].stats; }

  /// Sample indices (bytes 6..7) that a freeze fault sent in frozen frames, each with the
  /// first time it was sent frozen, per direction.
  const std::map<std::uint16_t, std::uint64_t>& frozenIndices(FaultDirection d) const {
    return dir_[static_cast<std::size_t>(d)].frozen_sent;
  }

  /// True if the plan has a freeze fault of direction d.
  bool hasFreeze(FaultDirection d) const;
  /// True if some freeze fault of direction d has now_us in its window.
  bool freezeActive(FaultDirection d, std::uint64_t now_us) const;

  /// Start of the earliest fault window (us); ~0 if the plan is empty.
  std::uint64_t firstStartUs() const { return first_start_us_; }
  /// End of the latest fault window, clipped to run end by the caller (us).
  std::uint64_t lastEndUs() const { return last_end_us_; }

 private:
  struct Active {
    FaultSpec spec;
    std::uint64_t start_us, end_us;
    std::mt19937_64 rng;
    std::uint64_t candidates = 0;  ///< frames / samples / periods counted for `every`
    std::map<std::uint32_t, CanFrame> last_before;  ///< freeze: last frame per id before start
  };
  struct Pending {
    std::uint64_t due_us;
    CanFrame frame;
  };
  struct Direction {
    std::vector<Active*> faults;
    std::deque<Pending> pending;                                   ///< delayed, by due time
    std::deque<std::pair<std::uint64_t, std::vector<CanFrame>>> history;  ///< for replay
    std::map<std::uint16_t, std::uint64_t> frozen_sent;
    FaultStats stats;
  };

  bool selected(Active& a);
  double uniform(Active& a);
  static bool matches(const Active& a, const CanFrame& f);
  static bool inWindow(const Active& a, std::uint64_t now_us) {
    return now_us >= a.start_us && now_us < a.end_us;
  }
  void applyOne(Active& a, Direction& d, std::uint64_t now_us, std::vector<CanFrame>& frames);

  std::uint64_t period_us_;
  std::vector<Active> all_;
  Direction dir_[kFaultDirections];
  std::uint64_t first_start_us_ = ~0ULL;
  std::uint64_t last_end_us_ = 0;
  std::size_t history_periods_ = 0;
};

/// True for a frame of direction d's ids (nav 0x100..0x103, cmd 0x120..0x123, standard data).
bool inFaultDirection(FaultDirection d, const CanFrame& f);

}  // namespace auv::sim
