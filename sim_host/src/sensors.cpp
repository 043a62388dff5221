// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/sensors.hpp"

#include <cmath>

namespace auv::sim {

namespace {

constexpr const char* kGroupNames[kSensorGroups] = {"position", "depth", "attitude"};
constexpr const char* kCoordNames[5] = {"x", "y", "z", "theta", "psi"};
constexpr double kMaxRateHz = 1000.0;
constexpr double kMaxLatencyS = 10.0;
// Update times k / rate are compared with the caller's t, which is itself a sum of periods:
// a nanosecond of slack keeps an update due "at" t from slipping to the next call.
constexpr double kTimeSlackS = 1e-9;

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

bool SensorSpec::identity() const {
  for (const SensorGroupSpec& g : group) {
    if (g.rate_hz != 0.0 || g.latency_s != 0.0 || g.dropout != 0.0) return false;
  }
  for (const CoordinateNoise& c : coord) {
    if (c.white_std != 0.0 || c.bias != 0.0 || c.bias_walk_std != 0.0) return false;
  }
  return true;
}

std::string validate(const SensorSpec& s) {
  for (std::size_t g = 0; g < kSensorGroups; ++g) {
    const SensorGroupSpec& x = s.group[g];
    const std::string n = kGroupNames[g];
    if (!finiteNonNegative(x.rate_hz) || x.rate_hz > kMaxRateHz)
      return n + ".rate_hz must be 0 (every sample) or in (0, 1000]";
    if (!finiteNonNegative(x.latency_s) || x.latency_s > kMaxLatencyS) return n + ".latency_s must be in [0, 10]";
    if (!finiteNonNegative(x.dropout) || x.dropout >= 1.0) return n + ".dropout must be in [0, 1)";
  }
  for (std::size_t c = 0; c < 5; ++c) {
    const CoordinateNoise& x = s.coord[c];
    const std::string n = kCoordNames[c];
    if (!finiteNonNegative(x.white_std)) return n + ".noise_std must be finite and >= 0";
    if (!std::isfinite(x.bias)) return n + ".bias must be finite";
    if (!finiteNonNegative(x.bias_walk_std)) return n + ".bias_walk_std must be finite and >= 0";
  }
  return "";
}

double SensorModel::Gaussian::uniform() { return static_cast<double>(gen() >> 11U) * 0x1.0p-53; }

double SensorModel::Gaussian::normal() {
  if (have_spare) {
    have_spare = false;
    return spare;
  }
  // 1 - u is in (0, 1]: the logarithm stays finite.
  const double r = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  const double a = 2.0 * 3.14159265358979323846 * uniform();
  spare = r * std::sin(a);
  have_spare = true;
  return r * std::cos(a);
}

SensorModel::SensorModel(const SensorSpec& spec)
    : spec_(spec),
      // One stream per group, from the seed: adding noise to one group leaves the others'.
      rng_{Gaussian(spec.seed * 3U + 0U), Gaussian(spec.seed * 3U + 1U), Gaussian(spec.seed * 3U + 2U)} {
  for (const SensorGroupSpec& g : spec_.group) max_latency_s_ = std::fmax(max_latency_s_, g.latency_s);
}

std::array<double, 5> SensorModel::trueAt(double t) const {
  if (t <= history_.front().t) return history_.front().eta;
  for (std::size_t i = history_.size(); i-- > 1;) {
    const Past& a = history_[i - 1];
    const Past& b = history_[i];
    if (a.t <= t && t <= b.t) {
      if (t == b.t || b.t == a.t) return b.eta;
      const double w = (t - a.t) / (b.t - a.t);
      std::array<double, 5> out{};
      for (std::size_t c = 0; c < 5; ++c) out[c] = a.eta[c] + w * (b.eta[c] - a.eta[c]);
      return out;
    }
  }
  return history_.back().eta;
}

void SensorModel::update(std::size_t g, double t_update, std::array<double, 5>& held) {
  GroupState& st = st_[g];
  Gaussian& rng = rng_[g];
  ++st.updates;
  const double dt = t_update - st.last_walk_t;
  st.last_walk_t = t_update;
  for (std::size_t c = 0; c < 5; ++c) {
    if (groupOf(c) != g) continue;
    // The bias walks in time whether or not this update is dropped.
    walk_[c] += spec_.coord[c].bias_walk_std * std::sqrt(dt > 0.0 ? dt : 0.0) * rng.normal();
  }
  const bool drop = rng.uniform() < spec_.group[g].dropout;
  if (drop && st.have_value) {
    ++st.dropped;
    return;
  }
  const std::array<double, 5> truth = trueAt(t_update - spec_.group[g].latency_s);
  for (std::size_t c = 0; c < 5; ++c) {
    if (groupOf(c) != g) continue;
    const CoordinateNoise& n = spec_.coord[c];
    held[c] = truth[c] + n.bias + walk_[c] + n.white_std * rng.normal();
  }
  st.have_value = true;
}

std::array<double, 5> SensorModel::measure(double t_s, const std::array<double, 5>& eta) {
  history_.push_back({t_s, eta});
  // Keep one state at or before the oldest time a latency can ask for.
  while (history_.size() > 2 && history_[1].t <= t_s - max_latency_s_) history_.pop_front();
  for (std::size_t g = 0; g < kSensorGroups; ++g) {
    const double rate = spec_.group[g].rate_hz;
    if (rate == 0.0) {
      update(g, t_s, held_);
      continue;
    }
    while (static_cast<double>(st_[g].next_update) / rate <= t_s + kTimeSlackS) {
      update(g, static_cast<double>(st_[g].next_update) / rate, held_);
      ++st_[g].next_update;
    }
  }
  return held_;
}

}  // namespace auv::sim
