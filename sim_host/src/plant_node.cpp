// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/plant_node.hpp"

#include <algorithm>
#include <cmath>

#include "auv/sim/mission_plan.hpp"

namespace auv::sim {
namespace {

HelixParams<double> helixOf(const Scenario& s) {
  return {s.ref_center_x_m, s.ref_center_y_m, s.ref_radius_m, s.ref_rate_rad_s, s.ref_z0_m,
          s.ref_descent_m_s, s.ref_pitch_rad, s.ref_yaw0_rad, s.ref_yaw_rate_rad_s};
}

}  // namespace

PlantNode::PlantNode(const Scenario& sc)
    : sc_(sc),
      plant_(sc.plant, sc.environment),
      s_(sc.initial),
      helix_(helixOf(sc)),
      sensors_(sc.sensors),
      thrusters_(sc.thruster_model, sc.thruster_max_force_n),
      ideal_sensors_(sc.sensors.identity()),
      ideal_thrusters_(sc.thruster_model.identity()),
      h_(sc.control_period_s),
      steps_(std::lround(sc.duration_s / sc.control_period_s)),
      sub_(std::lround(sc.control_period_s / sc.plant_step_s)),
      cmd_asm_(static_cast<std::uint8_t>(kNumThrusters)) {
  ThrusterSpec<double> spec[kNumThrusters];
  defaultThrusterLayout(spec, sc.thruster_max_force_n);
  (void)layout_.configure(spec);  // the scenario parser has checked the limit
  rows_.reserve(static_cast<std::size_t>(steps_) + 1);
  (void)mission_.load(missionOf(sc));  // rejected: truth() falls back to the helix
}

void PlantNode::sensorFrames(CanFrame (&frames)[proto::kNavFrameCount]) {
  proto::NavSample<double> n;
  n.sample_index = static_cast<std::uint16_t>(k_ & 0xFFFF);
  // Without sensor models the truth itself (the paper's world, unchanged bit for bit).
  const std::array<double, 5> truth{s_.eta[0], s_.eta[1], s_.eta[2], s_.eta[3], s_.eta[4]};
  const std::array<double, 5> eta = ideal_sensors_ ? truth : sensors_.measure(timeS(), truth);
  n.x_m = eta[0];
  n.y_m = eta[1];
  n.z_m = eta[2];
  n.theta_rad = eta[3];
  n.psi_rad = eta[4];  // toRaw() wraps it to (-pi, pi] as a compass would
  proto::NavSampleRaw raw;
  (void)proto::toRaw(n, raw);  // clamping at the bus's range is what a real sensor does too
  nav_enc_.encode(raw, frames);
  have_current_ = false;
}

bool PlantNode::onFrame(const CanFrame& f) {
  if (cmd_asm_.push(f) != proto::FrameStatus::Accepted) return false;
  proto::ThrusterCommandRaw c;
  if (!cmd_asm_.popCommand(c)) return false;
  latest_ = c;
  if (c.sample_index == static_cast<std::uint16_t>(k_ & 0xFFFF)) have_current_ = true;
  return have_current_;
}

void PlantNode::advance() {
  if (!have_current_) ++missed_;
  std::array<double, kNumThrusters> u{};
  for (std::size_t i = 0; i < kNumThrusters; ++i) u[i] = static_cast<double>(latest_.cmd[i]) / 8192.0;
  // The thrust of the forces f through the layout.
  auto thrustOf = [this](const std::array<double, kNumThrusters>& f) {
    typename ThrustAllocator<double, kNumThrusters>::Forces fv;
    for (std::size_t i = 0; i < kNumThrusters; ++i) fv(Eigen::Index(i)) = f[i];
    const Vec5<double> t = layout_.produced(fv);
    return Vec5d{t(0), t(1), t(2), t(3), t(4)};
  };
  // The row's thrust: the commanded force of the ideal thruster, else what the thrusters give
  // at t_k (their state from the last period).
  std::array<double, kNumThrusters> f{};
  if (ideal_thrusters_) {
    for (std::size_t i = 0; i < kNumThrusters; ++i) f[i] = u[i] * sc_.thruster_max_force_n;
  } else {
    f = thrusters_.forces();
  }
  Vec5d tau = thrustOf(f);

  const double t = timeS();
  const ReferenceSample<double> ref = truth(t);
  SampleRow row{};
  row.t_s = t;
  for (std::size_t i = 0; i < 5; ++i) {
    row.eta[i] = s_.eta[i];
    row.ref[i] = ref.r(Eigen::Index(i));
    row.tau[i] = tau[i];
  }
  row.ref_rate = {ref.rd(0), ref.rd(1), ref.rd(2)};
  const double ex = s_.eta[0] - ref.r(0), ey = s_.eta[1] - ref.r(1), ez = s_.eta[2] - ref.r(2);
  row.e_m = std::sqrt(ex * ex + ey * ey + ez * ez);
  row.status = have_current_ ? 0u : 1u;
  const ChannelTruth disturbance = plant_.channelTruth(t, s_);
  row.w = disturbance.w;
  row.f_total = disturbance.total;
  for (std::size_t i = 0; i < kNumThrusters; ++i) {
    row.cmd_pct[i] = 100.0 * proto::thrusterToPhysical<double>(latest_.cmd[i]);
  }
  rows_.push_back(row);

  if (k_ < steps_) {
    const double dt = h_ / static_cast<double>(sub_);
    for (long j = 0; j < sub_; ++j) {
      const double tj = t + static_cast<double>(j) * dt;
      if (!ideal_thrusters_) {
        // The thrusters move over the step; the plant sees their force at its end (held over
        // the 1 ms step, against thruster time constants of 10 ms and more).
        thrusters_.step(dt, u);
        tau = thrustOf(thrusters_.forces());
      }
      plant_.stepRk4(tj, dt, tau, s_);
      if (tj + dt >= sc_.window_start_s) {
        const ReferenceSample<double> rj = truth(tj + dt);
        const double dx = s_.eta[0] - rj.r(0), dy = s_.eta[1] - rj.r(1), dz = s_.eta[2] - rj.r(2);
        max_fine_ = std::max(max_fine_, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
  }
  ++k_;
  have_current_ = false;
}

CaseResult PlantNode::result(LawKind law, ScalarKind scalar) const {
  CaseResult r{sc_.name, law, scalar, rows_, {}, {}};
  std::vector<double> ts, es;
  ts.reserve(rows_.size());
  es.reserve(rows_.size());
  for (const SampleRow& row : rows_) {
    ts.push_back(row.t_s);
    es.push_back(row.e_m);
  }
  r.metrics = computeMetrics(ts, es, sc_.window_start_s, sc_.converge_threshold_m);
  r.metrics.max_fine_m = std::max(max_fine_, r.metrics.max_m);
  // A plant state that became NaN or infinite is not a result (its metrics would be NaN).
  for (const SampleRow& row : rows_) {
    bool finite = std::isfinite(row.e_m);
    for (double v : row.eta) finite = finite && std::isfinite(v);
    if (!finite) {
      r.status = RunStatus::kDiverged;
      break;
    }
  }
  return r;
}

}  // namespace auv::sim
