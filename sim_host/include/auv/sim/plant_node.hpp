// SPDX-License-Identifier: Apache-2.0
// The plant simulator as a bus node: it publishes navigation samples as the vehicle's
// navigation system would, receives the controller's thruster commands, maps them to thrust
// through the vehicle's thruster layout, and integrates the plant over one control period.
//
// Used in-process by auv-sim (over the in-memory bus) and as its own process by auv-plant
// (over SocketCAN): the same code on both sides of the bus, so the two runs agree bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "auv/core/can_frame.hpp"
#include "auv/core/protocol.hpp"
#include "auv/core/mission.hpp"
#include "auv/core/trajectory.hpp"
#include "auv/core/vehicle.hpp"
#include "auv/sim/metrics.hpp"
#include "auv/sim/plant.hpp"
#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"
#include "auv/sim/sensors.hpp"
#include "auv/sim/thruster_model.hpp"

namespace auv::sim {

class PlantNode {
 public:
  /// The scenario must have been validated by parseScenario().
  explicit PlantNode(const Scenario& sc);

  /// Number of control periods of the run (samples are 0..steps()).
  long steps() const { return steps_; }
  long sampleIndex() const { return k_; }
  double timeS() const { return static_cast<double>(k_) * h_; }
  bool finished() const { return k_ > steps_; }

  /// The four E2E-protected navigation frames of the current sample: the true pose, or what
  /// the scenario's sensor models measure of it (sensors.hpp).
  void sensorFrames(CanFrame (&frames)[proto::kNavFrameCount]);

  /// Feeds a received frame. True when it completed the command set answering the current
  /// sample (lockstep: the period may now be integrated).
  bool onFrame(const CanFrame& f);
  bool commandsForCurrentSample() const { return have_current_; }

  /// Records the current sample's row (state, reference, applied thrust, E), then integrates
  /// one control period with the latest commands held (zero-order hold; through the
  /// scenario's thruster models, stepped at the plant's step, if it has any) and moves to the
  /// next sample. Commands that did not answer this sample are held from before and counted.
  void advance();

  /// Metrics over the recorded rows (call after the last advance()); status kDiverged if a
  /// recorded state is not finite.
  CaseResult result(LawKind law, ScalarKind scalar) const;

  std::uint32_t missedSamples() const { return missed_; }
  const proto::ErrorCounters& commandErrors() const { return cmd_asm_.counters(); }
  const PlantState& state() const { return s_; }

 private:
  Scenario sc_;
  Plant plant_;
  PlantState s_;
  /// The reference E is measured against: the scenario's mission in double, as the scenario
  /// gives it (mission_plan.hpp); the controller flies the same mission as the bus carries it.
  /// A mission the rules reject (the controller then never arms) falls back to the helix.
  ReferenceSample<double> truth(double t_s) const { return mission_.loaded() ? mission_.sample(t_s) : helix_.sample(t_s); }
  HelixTrajectory<double> helix_;
  mission::MissionTrajectory<double> mission_;
  ThrustAllocator<double, kNumThrusters> layout_;
  SensorModel sensors_;
  ThrusterBank thrusters_;
  /// The scenario has no sensor model / no thruster model: the paper's arithmetic, unchanged.
  bool ideal_sensors_, ideal_thrusters_;
  double h_;
  long steps_, sub_;
  long k_ = 0;
  proto::NavEncoder nav_enc_;
  proto::ThrusterCommandAssembler cmd_asm_;
  proto::ThrusterCommandRaw latest_{};
  bool have_current_ = false;
  std::uint32_t missed_ = 0;
  std::vector<SampleRow> rows_;
  double max_fine_ = 0;
};

}  // namespace auv::sim
