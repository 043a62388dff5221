// SPDX-License-Identifier: Apache-2.0
// The control task's cold storage (TaskStore): what a control step reads at most through a
// pointer and never keeps in its own state. The configuration in force, the parameter server's
// staged sets, the fixed reference, the mission link with its transfer buffers and its planned
// trajectory, and the thruster stage built from the configuration (allocator, curves, command
// scales): 8704 B on the MCU targets.
//
// Contract:
//   * One store per ControlTask, given to the task's constructor and outliving it. The task
//     keeps references into it; two tasks on one store would share their configuration and
//     their mission, so that is never done.
//   * Construct it from the configuration the task starts with; after that the task alone
//     changes it (parameters applied between two steps, missions loaded over the bus). Read it
//     through the task's accessors (config(), mission(), parameters()), not here.
//   * It is a separate object so that the board can place it apart from the task's hot state.
//     On a part with tightly coupled or core-coupled memory, the task (about 1.2 KiB) can go into
//     that memory and the store into ordinary SRAM: a step reads the thruster stage (about
//     420 B, mostly the allocator's two matrices) and a few words of the configuration.
//
// No heap, no exceptions; construction is O(sizeof).
#pragma once

#include "auv/app/mission_link.hpp"
#include "auv/app/param_server.hpp"
#include "auv/app/task_config.hpp"
#include "auv/app/thruster_stage.hpp"
#include "auv/core/trajectory.hpp"

namespace auv::app {

template <class T>
struct TaskStore {
  explicit TaskStore(const TaskConfig<T>& c) noexcept
      : cfg(c), traj(c.reference, c.reference_period_s), mission(c.reference_period_s) {}

  TaskStore(const TaskStore&) = delete;
  TaskStore& operator=(const TaskStore&) = delete;

  TaskConfig<T> cfg;          ///< the configuration in force
  HelixTrajectory<T> traj;    ///< cfg.reference, flown when cfg.require_mission is false
  MissionLink<T> mission;     ///< MisData receiver, the loaded mission and its start
  ParamServer<T> params;      ///< ParamReq server and its staged sets
  ThrusterStage<T> thrusters; ///< allocator, curves and scales from cfg (ControlTask::start)
};

}  // namespace auv::app
