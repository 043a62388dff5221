// SPDX-License-Identifier: Apache-2.0
// The decoupling map (core/include/auv/core/decoupling.hpp) with an inertia whose five entries
// are all different. The paper's Table 1 has m22 = m33 and m55 = m66, so a map that uses one
// for the other gives the same numbers there; here every entry is distinct, and both maps are
// checked against B built independently from its definition (docs/design.md, section 2):
//   B = blockdiag(R(theta, psi) diag(1/m11, 1/m22, 1/m33), 1/m55, 1/(m66 cos(theta)))
// with R = Rz(psi) Ry(theta), and against each other (B B^-1 = I).
#include <cmath>

#include <Eigen/Dense>

#include "auv/core/decoupling.hpp"
#include "auv/core/paper_params.hpp"
#include "auv/core/tracking_controller.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using auv::Attitude;
using auv::Vec5;
using auv::VehicleInertia;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// Every entry distinct, none a multiple of another's simple ratio (kg, kg, kg, kg m^2, kg m^2).
constexpr VehicleInertia<double> kInertia{180.0, 230.0, 310.0, 55.0, 95.0};
constexpr double kLimitRad = auv::OpenChoices::kPitchLimitRad;

Mat5 bFromDefinition(double theta, double psi, const VehicleInertia<double>& m) {
  Eigen::Matrix3d rz, ry;
  rz << std::cos(psi), -std::sin(psi), 0, std::sin(psi), std::cos(psi), 0, 0, 0, 1;
  ry << std::cos(theta), 0, std::sin(theta), 0, 1, 0, -std::sin(theta), 0, std::cos(theta);
  Mat5 b = Mat5::Zero();
  b.topLeftCorner<3, 3>() = rz * ry * Eigen::Vector3d(1 / m.m11, 1 / m.m22, 1 / m.m33).asDiagonal();
  b(3, 3) = 1 / m.m55;
  b(4, 4) = 1 / (m.m66 * std::cos(theta));
  return b;
}

// Attitudes: level, both signs of pitch and heading, and one inside the guard near its edge.
const double kAttitudes[][2] = {{0.0, 0.0}, {0.3, -2.1}, {-0.7, 0.9}, {1.2, 3.0}, {-1.3, -0.4}};

// Relative tolerance of a handful of products and sums of doubles.
constexpr double kRelTol = 1e-12;

void checkVectorsClose(const Vec5<double>& want, const Vec5<double>& got) {
  for (Eigen::Index i = 0; i < 5; ++i)
    DOUBLES_EQUAL(want(i), got(i), kRelTol * (1.0 + want.cwiseAbs().maxCoeff()));
}

}  // namespace

TEST_GROUP(DistinctInertia){};

TEST(DistinctInertia, ThrustFromVirtualIsTheInverseOfBInEveryColumn) {
  for (const auto& att : kAttitudes) {
    const Attitude<double> a = auv::makeAttitude(att[0], att[1], kLimitRad);
    CHECK_FALSE(a.pitch_guarded);
    const Mat5 b_inv = bFromDefinition(att[0], att[1], kInertia).inverse();
    for (Eigen::Index j = 0; j < 5; ++j) {
      const Vec5<double> u = Vec5<double>::Unit(j);
      checkVectorsClose(b_inv.col(j), auv::thrustFromVirtual(u, a, kInertia));
    }
  }
}

TEST(DistinctInertia, VirtualFromThrustIsBInEveryColumn) {
  for (const auto& att : kAttitudes) {
    const Attitude<double> a = auv::makeAttitude(att[0], att[1], kLimitRad);
    const Mat5 b = bFromDefinition(att[0], att[1], kInertia);
    for (Eigen::Index j = 0; j < 5; ++j) {
      const Vec5<double> tau = Vec5<double>::Unit(j);
      checkVectorsClose(b.col(j), auv::virtualFromThrust(tau, a, kInertia));
    }
  }
}

TEST(DistinctInertia, LevelAttitudeScalesEachAxisByItsOwnInertia) {
  const Attitude<double> a = auv::makeAttitude(0.0, 0.0, kLimitRad);
  const Vec5<double> u = (Vec5<double>() << 1.0, 2.0, 3.0, 4.0, 5.0).finished();
  const Vec5<double> tau = auv::thrustFromVirtual(u, a, kInertia);
  DOUBLES_EQUAL(kInertia.m11 * 1.0, tau(0), 1e-12);
  DOUBLES_EQUAL(kInertia.m22 * 2.0, tau(1), 1e-12);
  DOUBLES_EQUAL(kInertia.m33 * 3.0, tau(2), 1e-12);
  DOUBLES_EQUAL(kInertia.m55 * 4.0, tau(3), 1e-12);
  DOUBLES_EQUAL(kInertia.m66 * 5.0, tau(4), 1e-12);
}

TEST(DistinctInertia, TheTwoMapsAreInverseOfEachOther) {
  const Vec5<double> u = (Vec5<double>() << 0.7, -1.1, 0.4, -0.25, 0.6).finished();
  for (const auto& att : kAttitudes) {
    const Attitude<double> a = auv::makeAttitude(att[0], att[1], kLimitRad);
    checkVectorsClose(u, auv::virtualFromThrust(auv::thrustFromVirtual(u, a, kInertia), a, kInertia));
  }
}

// The controller composes through the configured inertia: doubling one entry doubles exactly
// that entry's thrust at level attitude (the others unchanged).
TEST(DistinctInertia, ControllerThrustFollowsEachConfiguredInertia) {
  auv::ControllerConfig<double> cfg = auv::paperControllerConfig<double>();
  cfg.inertia = kInertia;
  const auv::Measurement<double> m{0.5, -0.4, 0.3, 0.0, 0.0};
  auv::ReferenceSample<double> ref;
  ref.r.setZero();
  ref.rd.setZero();
  ref.rdd.setZero();
  ref.r(auv::kChTheta) = 0.05;
  ref.r(auv::kChPsi) = -0.08;
  auv::TrackingController<double> base(cfg);
  const auv::ControlOutput<double> out = base.update(m, ref);
  for (int axis = 0; axis < 5; ++axis) {
    auv::ControllerConfig<double> c2 = cfg;
    double* entries[] = {&c2.inertia.m11, &c2.inertia.m22, &c2.inertia.m33, &c2.inertia.m55,
                         &c2.inertia.m66};
    *entries[axis] *= 2.0;
    auv::TrackingController<double> ctl(c2);
    const auv::ControlOutput<double> o2 = ctl.update(m, ref);
    for (Eigen::Index i = 0; i < 5; ++i) {
      const double want = out.tau(i) * (i == axis ? 2.0 : 1.0);
      DOUBLES_EQUAL(want, o2.tau(i), 1e-12 * (1.0 + std::fabs(want)));
    }
  }
}
