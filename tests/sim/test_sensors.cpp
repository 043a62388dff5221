// SPDX-License-Identifier: Apache-2.0
// Sensor models (sim_host/.../sensors.hpp): the measured noise statistics match the configured
// ones (white noise, bias, random-walk bias), each group updates at its own rate, measures the
// state of t - latency, drops the configured fraction of updates and holds its last value; a
// run is its seed, bit for bit; the default model is the identity; validate() names bad fields.
#include <cmath>
#include <vector>

#include "auv/sim/sensors.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

constexpr double kH = 0.05;

std::array<double, 5> pose(double t) { return {1.0 + 0.5 * t, -2.0 + 0.1 * t, 3.0 + 0.01 * t, 0.02 * t, 0.3 - 0.01 * t}; }

struct Stats {
  double mean = 0, std = 0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= double(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / double(v.size() - 1));
  return s;
}

}  // namespace

TEST_GROUP(Sensors){};

TEST(Sensors, TheDefaultModelIsTheTruth) {
  SensorSpec spec;
  CHECK(spec.identity());
  STRCMP_EQUAL("", validate(spec).c_str());
  SensorModel m(spec);
  for (int k = 0; k < 100; ++k) {
    const auto truth = pose(k * kH);
    const auto got = m.measure(k * kH, truth);
    for (int c = 0; c < 5; ++c) DOUBLES_EQUAL(truth[c], got[c], 0.0);
  }
}

TEST(Sensors, WhiteNoiseAndBiasHaveTheConfiguredStatistics) {
  SensorSpec spec;
  const double std_[5] = {0.5, 0.2, 0.05, 0.01, 0.02}, bias[5] = {0.3, -0.1, 0.02, 0.0, -0.005};
  for (int c = 0; c < 5; ++c) spec.coord[c] = {std_[c], bias[c], 0.0};
  CHECK_FALSE(spec.identity());
  SensorModel m(spec);
  const int n = 100000;
  std::vector<double> err[5];
  for (int k = 0; k < n; ++k) {
    const auto truth = pose(k * kH);
    const auto got = m.measure(k * kH, truth);
    for (int c = 0; c < 5; ++c) err[c].push_back(got[c] - truth[c]);
  }
  for (int c = 0; c < 5; ++c) {
    const Stats s = stats(err[c]);
    // Standard errors at n = 1e5: the mean to 0.32 % of std, the std to 0.22 %; 5 of them.
    DOUBLES_EQUAL(bias[c], s.mean, 5.0 * 0.0032 * std_[c]);
    DOUBLES_EQUAL(std_[c], s.std, 5.0 * 0.0022 * std_[c]);
  }
  // Coordinates are independent: x and y errors uncorrelated.
  double cov = 0;
  for (int k = 0; k < n; ++k) cov += (err[0][k] - bias[0]) * (err[1][k] - bias[1]);
  cov /= n * std_[0] * std_[1];
  CHECK(std::fabs(cov) < 5.0 / std::sqrt(double(n)));
}

TEST(Sensors, TheRandomWalkBiasGrowsWithTheSquareRootOfTime) {
  // Var(walk(t)) = s^2 t: over 400 independent runs of 100 s, the std at 100 s is s * 10.
  const double s = 0.02;
  const int runs = 400;
  std::vector<double> at25, at100;
  for (int r = 0; r < runs; ++r) {
    SensorSpec spec;
    spec.coord[2].bias_walk_std = s;
    spec.seed = 1000 + std::uint64_t(r);
    SensorModel m(spec);
    for (int k = 0; k <= 2000; ++k) {
      (void)m.measure(k * kH, pose(k * kH));
      if (k == 500) at25.push_back(m.walk(2));
    }
    at100.push_back(m.walk(2));
  }
  // The std of a std estimate from 400 samples is 3.5 %: 4 of them.
  DOUBLES_EQUAL(s * 5.0, stats(at25).std, 0.14 * s * 5.0);
  DOUBLES_EQUAL(s * 10.0, stats(at100).std, 0.14 * s * 10.0);
  DOUBLES_EQUAL(0.0, stats(at100).mean, 4.0 * s * 10.0 / std::sqrt(double(runs)));
}

TEST(Sensors, EachGroupUpdatesAtItsOwnRateAndHoldsInBetween) {
  SensorSpec spec;
  spec.group[kGroupPosition].rate_hz = 2.0;  // every 10th sample of 20 Hz
  spec.group[kGroupDepth].rate_hz = 5.0;     // every 4th
  SensorModel m(spec);
  for (int k = 0; k < 200; ++k) {
    const double t = k * kH;
    const auto got = m.measure(t, pose(t));
    const auto pos_at = pose(std::floor(t * 2.0 + 1e-9) / 2.0);
    const auto depth_at = pose(std::floor(t * 5.0 + 1e-9) / 5.0);
    DOUBLES_EQUAL(pos_at[0], got[0], 1e-12);
    DOUBLES_EQUAL(pos_at[1], got[1], 1e-12);
    DOUBLES_EQUAL(depth_at[2], got[2], 1e-12);
    DOUBLES_EQUAL(pose(t)[3], got[3], 0.0);  // the AHRS at every sample
  }
  LONGS_EQUAL(20, m.updates(kGroupPosition));
  LONGS_EQUAL(50, m.updates(kGroupDepth));
  LONGS_EQUAL(200, m.updates(kGroupAttitude));
}

TEST(Sensors, AnUpdateMeasuresTheStateOfLatencyAgo) {
  SensorSpec spec;
  spec.group[kGroupAttitude].latency_s = 0.2;    // 4 periods
  spec.group[kGroupPosition].latency_s = 0.075;  // between two samples: interpolated
  SensorModel m(spec);
  for (int k = 0; k < 100; ++k) {
    const double t = k * kH;
    const auto got = m.measure(t, pose(t));
    const double ta = t - 0.2 < 0 ? 0 : t - 0.2, tp = t - 0.075 < 0 ? 0 : t - 0.075;
    DOUBLES_EQUAL(pose(ta)[4], got[4], 1e-12);
    DOUBLES_EQUAL(pose(tp)[0], got[0], 1e-12);
    DOUBLES_EQUAL(pose(t)[2], got[2], 0.0);
  }
}

TEST(Sensors, DropoutsMissTheConfiguredFractionAndHoldTheLastValue) {
  SensorSpec spec;
  spec.group[kGroupDepth].dropout = 0.3;
  SensorModel m(spec);
  double last = 0;
  int held = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = k * kH;
    const auto got = m.measure(t, pose(t));
    if (got[2] != pose(t)[2]) {
      DOUBLES_EQUAL(last, got[2], 0.0);
      ++held;
    }
    last = got[2];
  }
  LONGS_EQUAL(held, m.dropped(kGroupDepth));
  // Binomial: std of the fraction sqrt(0.21 / n) = 0.0032; 5 of them.
  DOUBLES_EQUAL(0.3, double(held) / n, 0.016);
  LONGS_EQUAL(0, m.dropped(kGroupPosition));
}

TEST(Sensors, ARunIsItsSeedBitForBit) {
  SensorSpec spec;
  for (auto& c : spec.coord) c = {0.1, 0.01, 0.001};
  spec.group[kGroupPosition] = {5.0, 0.1, 0.1};
  auto run = [&](std::uint64_t seed) {
    SensorSpec s = spec;
    s.seed = seed;
    SensorModel m(s);
    std::vector<double> out;
    for (int k = 0; k < 500; ++k)
      for (double v : m.measure(k * kH, pose(k * kH))) out.push_back(v);
    return out;
  };
  const auto a = run(7), b = run(7), c = run(8);
  LONGS_EQUAL(a.size(), b.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i] == b[i]);
    differ += a[i] != c[i];
  }
  CHECK(differ > int(a.size()) / 2);
}

TEST(Sensors, ValidateNamesTheFirstBadField) {
  auto bad = [](void (*edit)(SensorSpec&)) {
    SensorSpec s;
    edit(s);
    return validate(s);
  };
  STRCMP_CONTAINS("position.rate_hz", bad([](SensorSpec& s) { s.group[0].rate_hz = -1; }).c_str());
  STRCMP_CONTAINS("depth.rate_hz", bad([](SensorSpec& s) { s.group[1].rate_hz = 1001; }).c_str());
  STRCMP_CONTAINS("attitude.latency_s", bad([](SensorSpec& s) { s.group[2].latency_s = 10.5; }).c_str());
  STRCMP_CONTAINS("position.dropout", bad([](SensorSpec& s) { s.group[0].dropout = 1.0; }).c_str());
  STRCMP_CONTAINS("psi.noise_std", bad([](SensorSpec& s) { s.coord[4].white_std = -0.1; }).c_str());
  STRCMP_CONTAINS("x.bias", bad([](SensorSpec& s) { s.coord[0].bias = std::nan(""); }).c_str());
  STRCMP_CONTAINS("z.bias_walk_std", bad([](SensorSpec& s) { s.coord[2].bias_walk_std = INFINITY; }).c_str());
  STRCMP_EQUAL("", bad([](SensorSpec& s) { s.group[0] = {1000.0, 10.0, 0.999}; }).c_str());
}
