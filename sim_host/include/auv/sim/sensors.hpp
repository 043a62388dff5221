// SPDX-License-Identifier: Apache-2.0
// Sensor models of the plant node: what a real vehicle's navigation gives the controller instead
// of the true pose. Three sensor groups, each with its own update rate, latency and dropouts:
//
//   position  x, y     an acoustic fix or a DVL-aided INS (1..10 Hz on a real vehicle)
//   depth     z        a pressure sensor
//   attitude  theta, psi  an AHRS
//
// and per coordinate white noise, a constant bias and a random-walk bias. A group updates at
// t = k / rate_hz (k = 0, 1, ...; rate 0 = at every call), measures the true state of
// t - latency_s, and misses an update with probability dropout (it then holds the last value, as
// a navigation filter forwards its last fix). Between updates the last value is held.
//
// Everything comes from one seeded generator per group (a 64-bit Mersenne Twister, whose output
// the C++ standard fixes, and our own Box-Muller, so that a run is scenario + seed and the same
// bit for bit on every standard library). All off by default: a default SensorSpec gives the
// true state at every call, bit-identical to no model at all.
//
// Host only (sim_host): may use the heap. Bad input: validate() names the first bad field.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <string>

namespace auv::sim {

/// Noise of one measured coordinate (units of the coordinate: m or rad).
struct CoordinateNoise {
  double white_std = 0.0;       ///< std of the white noise added to every update, >= 0
  double bias = 0.0;            ///< constant bias
  double bias_walk_std = 0.0;   ///< random-walk bias: std of its growth per sqrt(s), >= 0
};

struct SensorGroupSpec {
  double rate_hz = 0.0;    ///< updates per second, 0 = every call; else in (0, 1000]
  double latency_s = 0.0;  ///< age of the measured state at an update, in [0, 10] s
  double dropout = 0.0;    ///< probability that an update is missed, in [0, 1)
};

enum SensorGroup : std::uint8_t { kGroupPosition = 0, kGroupDepth = 1, kGroupAttitude = 2 };
inline constexpr std::size_t kSensorGroups = 3;

struct SensorSpec {
  std::array<SensorGroupSpec, kSensorGroups> group{};
  std::array<CoordinateNoise, 5> coord{};  ///< x, y, z, theta, psi
  std::uint64_t seed = 1;

  /// True when the model changes nothing (the default): the plant node may skip it.
  bool identity() const;
};

/// "" if spec is usable, else the first bad field and why ("position.rate_hz must be ...").
std::string validate(const SensorSpec& spec);

/// The group of each coordinate: x, y -> position, z -> depth, theta, psi -> attitude.
constexpr SensorGroup groupOf(std::size_t coordinate) {
  return coordinate < 2 ? kGroupPosition : (coordinate == 2 ? kGroupDepth : kGroupAttitude);
}

class SensorModel {
 public:
  /// spec must pass validate().
  explicit SensorModel(const SensorSpec& spec);

  /// The measurement at time t_s (>= the previous call's t_s) of the true pose eta =
  /// [x y z theta psi] at t_s. Heading noise may take psi outside (-pi, pi]: the plant node wraps.
  std::array<double, 5> measure(double t_s, const std::array<double, 5>& eta);

  /// Updates so far per group, and how many of them were dropped.
  std::uint64_t updates(SensorGroup g) const { return st_[g].updates; }
  std::uint64_t dropped(SensorGroup g) const { return st_[g].dropped; }
  /// The random-walk part of a coordinate's bias now.
  double walk(std::size_t coordinate) const { return walk_[coordinate]; }

 private:
  struct Gaussian {
    std::mt19937_64 gen;
    bool have_spare = false;
    double spare = 0.0;
    explicit Gaussian(std::uint64_t seed) : gen(seed) {}
    double uniform();  ///< in [0, 1), 53 bits
    double normal();   ///< standard normal, Box-Muller
  };
  struct GroupState {
    std::uint64_t next_update = 0;  ///< k of the next update time k / rate
    std::uint64_t updates = 0, dropped = 0;
    bool have_value = false;
    double last_walk_t = 0.0;
  };
  struct Past {
    double t;
    std::array<double, 5> eta;
  };

  std::array<double, 5> trueAt(double t) const;
  void update(std::size_t g, double t_update, std::array<double, 5>& held);

  SensorSpec spec_;
  double max_latency_s_ = 0.0;  ///< the largest group latency: how much history to keep
  std::array<Gaussian, kSensorGroups> rng_;
  std::array<GroupState, kSensorGroups> st_{};
  std::array<double, 5> walk_{};
  std::array<double, 5> held_{};
  std::deque<Past> history_;
};

}  // namespace auv::sim
