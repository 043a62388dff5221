// SPDX-License-Identifier: Apache-2.0
// The designed constants of the core, pinned to their sources: a change to one of them must be a
// decision (and this test's edit), never a slip. Other suites read these values from the code,
// so they cannot notice a changed value; this one states them.
//   - paperControllerConfig(): Zhang et al. 2023, Section 4 and Table 1 (h, w0, the NTSM gains
//     per channel, the inertia);
//   - OpenChoices: the README's "The LADRC baseline" (wc = 0.3 rad/s, rate fed forward,
//     acceleration not) and the decoupling guard at 80 degrees (paper_params.hpp);
//   - defaultThrusterLayout(): the six-thruster layout documented in vehicle.hpp.
#include <cmath>

#include "auv/core/paper_params.hpp"
#include "auv/core/vehicle.hpp"

#include <CppUTest/TestHarness.h>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct PaperGains {
  double beta, lambda, j, sigma;
};
// Section 4 of the paper, channels x, y, z, theta, psi.
constexpr PaperGains kPaperNtsm[5] = {
    {0.60, 15.0 / 13.0, 0.60, 1.00},
    {0.75, 13.0 / 11.0, 0.65, 0.85},
    {0.55, 15.0 / 13.0, 0.75, 0.80},
    {0.25, 11.0 / 9.0, 0.50, 0.52},
    {0.20, 17.0 / 15.0, 0.50, 0.55},
};

}  // namespace

TEST_GROUP(DesignedConstants){};

TEST(DesignedConstants, PaperControllerIsSectionFourAndTableOne) {
  const auv::ControllerConfig<double> c = auv::paperControllerConfig<double>();
  CHECK(c.law == auv::LawKind::kNtsm);
  DOUBLES_EQUAL(0.05, c.period_s, 0.0);
  DOUBLES_EQUAL(15.0, c.observer_bw_rad_s, 0.0);
  for (int i = 0; i < 5; ++i) {
    DOUBLES_EQUAL(kPaperNtsm[i].beta, c.ntsm[i].beta, 0.0);
    DOUBLES_EQUAL(kPaperNtsm[i].lambda, c.ntsm[i].lambda, 0.0);
    DOUBLES_EQUAL(kPaperNtsm[i].j, c.ntsm[i].j, 0.0);
    DOUBLES_EQUAL(kPaperNtsm[i].sigma, c.ntsm[i].sigma, 0.0);
  }
  DOUBLES_EQUAL(215.0, c.inertia.m11, 0.0);
  DOUBLES_EQUAL(265.0, c.inertia.m22, 0.0);
  DOUBLES_EQUAL(265.0, c.inertia.m33, 0.0);
  DOUBLES_EQUAL(80.0, c.inertia.m55, 0.0);
  DOUBLES_EQUAL(80.0, c.inertia.m66, 0.0);
}

TEST(DesignedConstants, OpenChoicesAreTheDocumentedOnes) {
  DOUBLES_EQUAL(80.0 * kPi / 180.0, auv::OpenChoices::kPitchLimitRad, 1e-15);
  const auv::ControllerConfig<double> c = auv::paperControllerConfig<double>(auv::LawKind::kLadrc);
  CHECK(c.law == auv::LawKind::kLadrc);
  DOUBLES_EQUAL(80.0 * kPi / 180.0, c.pitch_limit_rad, 1e-15);
  for (int i = 0; i < 5; ++i) {
    DOUBLES_EQUAL(0.3, c.ladrc[i].wc_rad_s, 0.0);
    CHECK_TRUE(c.ladrc[i].feed_rate);
    CHECK_FALSE(c.ladrc[i].feed_accel);
  }
}

TEST(DesignedConstants, DefaultLayoutIsTheDocumentedSixThrusters) {
  auv::ThrusterSpec<double> t[auv::kNumThrusters];
  auv::defaultThrusterLayout(t, 123.0);
  // {x, y, z, dir_x, dir_y, dir_z} of vehicle.hpp's table: surge pair at y = -+0.30 m, sway and
  // heave pairs at x = +-0.60 m.
  const double want[auv::kNumThrusters][6] = {
      {0, -0.30, 0, 1, 0, 0}, {0, 0.30, 0, 1, 0, 0},  {0.60, 0, 0, 0, 1, 0},
      {-0.60, 0, 0, 0, 1, 0}, {0.60, 0, 0, 0, 0, 1}, {-0.60, 0, 0, 0, 0, 1},
  };
  for (std::size_t i = 0; i < auv::kNumThrusters; ++i) {
    DOUBLES_EQUAL(want[i][0], t[i].pos_x_m, 0.0);
    DOUBLES_EQUAL(want[i][1], t[i].pos_y_m, 0.0);
    DOUBLES_EQUAL(want[i][2], t[i].pos_z_m, 0.0);
    DOUBLES_EQUAL(want[i][3], t[i].dir_x, 0.0);
    DOUBLES_EQUAL(want[i][4], t[i].dir_y, 0.0);
    DOUBLES_EQUAL(want[i][5], t[i].dir_z, 0.0);
    DOUBLES_EQUAL(123.0, t[i].max_force_n, 0.0);
  }
}
