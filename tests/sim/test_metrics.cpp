// SPDX-License-Identifier: Apache-2.0
// Metrics (sim_host/src/metrics.cpp) on hand-built series whose answers are read off by eye.
#include <vector>

#include "auv/sim/metrics.hpp"

#include <CppUTest/TestHarness.h>

namespace {
using auv::sim::computeMetrics;
using auv::sim::Metrics;

const std::vector<double> kT = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
}  // namespace

TEST_GROUP(Metrics){};

TEST(Metrics, MaxMinAverageCoverOnlySamplesFromWindowStartOn) {
  const std::vector<double> e = {9, 8, 7, 0.5, 0.2, 0.4, 0.1, 0.3, 0.2, 0.3};
  // Window from t = 3 (inclusive): 0.5 0.2 0.4 0.1 0.3 0.2 0.3 -> max 0.5, min 0.1, avg 2.0/7.
  const Metrics m = computeMetrics(kT, e, 3.0, 1.0);
  DOUBLES_EQUAL(3.0, m.window_start_s, 0);
  LONGS_EQUAL(7, m.samples_in_window);
  DOUBLES_EQUAL(0.5, m.max_m, 0);
  DOUBLES_EQUAL(0.1, m.min_m, 0);
  DOUBLES_EQUAL(2.0 / 7, m.avg_m, 1e-15);
  // Start between samples: from t = 2.5 the same seven.
  LONGS_EQUAL(7, computeMetrics(kT, e, 2.5, 1.0).samples_in_window);
  // Whole series.
  const Metrics all = computeMetrics(kT, e, 0.0, 1.0);
  LONGS_EQUAL(10, all.samples_in_window);
  DOUBLES_EQUAL(9.0, all.max_m, 0);
  DOUBLES_EQUAL(26.0 / 10, all.avg_m, 1e-15);
}

TEST(Metrics, EmptyWindowGivesZerosAndNoSamples) {
  const std::vector<double> e = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const Metrics m = computeMetrics(kT, e, 9.5, 1.0);
  LONGS_EQUAL(0, m.samples_in_window);
  DOUBLES_EQUAL(0, m.max_m, 0);
  DOUBLES_EQUAL(0, m.min_m, 0);
  DOUBLES_EQUAL(0, m.avg_m, 0);
  const Metrics none = computeMetrics({}, {}, 0.0, 1.0);
  LONGS_EQUAL(0, none.samples_in_window);
  DOUBLES_EQUAL(-1, none.converge_s, 0);
}

// converge_s: the earliest sample time after which E stays below the threshold to the end.
TEST(Metrics, ConvergeTimeIsStartOfFinalRunBelowThreshold) {
  // Below at t = 1, above again at t = 2, below from t = 3 on.
  const std::vector<double> e = {1.0, 0.01, 0.5, 0.02, 0.01, 0.03, 0.04, 0.01, 0.0, 0.049};
  DOUBLES_EQUAL(3.0, computeMetrics(kT, e, 0.0, 0.05).converge_s, 0);
  // Independent of the metrics window.
  DOUBLES_EQUAL(3.0, computeMetrics(kT, e, 8.0, 0.05).converge_s, 0);
  // Everything below: the first sample.
  const std::vector<double> low(10, 0.01);
  DOUBLES_EQUAL(0.0, computeMetrics(kT, low, 0.0, 0.05).converge_s, 0);
}

TEST(Metrics, ConvergeTimeIsNegativeWhenLastSampleIsAbove) {
  const std::vector<double> e = {1.0, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.2};
  CHECK(computeMetrics(kT, e, 0.0, 0.05).converge_s < 0);
  // "Below" is strict: ending exactly at the threshold has not converged.
  const std::vector<double> at = {0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.05};
  CHECK(computeMetrics(kT, at, 0.0, 0.05).converge_s < 0);
  // A sample exactly at the threshold in the middle restarts the run after it.
  const std::vector<double> mid = {0.01, 0.01, 0.05, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01};
  DOUBLES_EQUAL(3.0, computeMetrics(kT, mid, 0.0, 0.05).converge_s, 0);
}

TEST(Metrics, ConvergeTimeUsesSampleTimesNotIndices) {
  const std::vector<double> t = {0.0, 0.05, 0.1, 0.15, 0.2};
  const std::vector<double> e = {3.0, 2.0, 0.04, 0.03, 0.02};
  DOUBLES_EQUAL(0.1, computeMetrics(t, e, 0.0, 0.05).converge_s, 0);
}
