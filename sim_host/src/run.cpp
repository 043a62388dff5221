// SPDX-License-Identifier: Apache-2.0
#include "auv/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "auv/core/fixed_eigen.hpp"
#include "auv/core/fixed_math.hpp"
#include "auv/hal/memory_can.hpp"
#include "auv/sim/fault.hpp"
#include "auv/sim/fault_metrics.hpp"
#include "auv/sim/forwarding_bus.hpp"
#include "auv/sim/plant_node.hpp"
#include "auv/sim/supervisor_node.hpp"
#include "auv/sim/task_config.hpp"

namespace auv::sim {

const char* scalarName(ScalarKind s) {
  switch (s) {
    case ScalarKind::kDouble: return "double";
    case ScalarKind::kFloat: return "float";
    case ScalarKind::kFixed: return "fixed";
  }
  return "?";
}
const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kStartFailed: return "start_failed";
    case RunStatus::kDiverged: return "diverged";
  }
  return "?";
}

const char* lawName(LawKind l) {
  switch (l) {
    case LawKind::kNtsm: return "ntsm";
    case LawKind::kLadrc: return "ladrc";
    case LawKind::kPid: return "pid";
  }
  return "?";
}

bool parseScalar(const std::string& s, ScalarKind& out) {
  if (s == "double") out = ScalarKind::kDouble;
  else if (s == "float") out = ScalarKind::kFloat;
  else if (s == "fixed") out = ScalarKind::kFixed;
  else return false;
  return true;
}

bool parseLaw(const std::string& s, LawKind& out) {
  if (s == "ntsm") out = LawKind::kNtsm;
  else if (s == "ladrc") out = LawKind::kLadrc;
  else if (s == "pid") out = LawKind::kPid;
  else return false;
  return true;
}

namespace {

/// Forwards to a port and shows every accepted push to the tap.
class TappedBus final : public ForwardingCanBus {
 public:
  TappedBus(hal::ICanBus& inner, IFrameTap* tap, const std::uint64_t& now_us)
      : ForwardingCanBus(inner), tap_(tap), now_us_(now_us) {}
  ~TappedBus() = default;

  hal::PushResult push(std::uint64_t deadline_us, const CanFrame& f) noexcept override {
    const hal::PushResult r = inner().push(deadline_us, f);
    if (r == hal::PushResult::Accepted && tap_ != nullptr) tap_->onFrame(now_us_, f);
    return r;
  }

 private:
  IFrameTap* tap_;
  const std::uint64_t& now_us_;
};

struct ControllerState {
  std::array<double, 5> z1, z2, z3, sigma, u_virtual;
};

// What the controller holds after the latest step, in double for the CSV (host-side inspection).
template <class T>
ControllerState controllerState(const TrackingController<T>& c) {
  ControllerState s{};
  for (std::size_t i = 0; i < 5; ++i) {
    const auto k = Eigen::Index(i);
    const LesoState<T>& o = c.observer(i);
    s.z1[i] = Math<T>::toDouble(o.z1());
    s.z2[i] = Math<T>::toDouble(o.z2());
    s.z3[i] = Math<T>::toDouble(o.z3());
    s.sigma[i] = c.hasSlidingVariable() ? Math<T>::toDouble(c.slidingVariables()(k)) : std::nan("");
    s.u_virtual[i] = Math<T>::toDouble(c.appliedVirtualControl()(k));
  }
  return s;
}

// One path from sensor frame to thruster frame: the plant node and the firmware's control
// task exchange the vehicle's CAN frames over the in-memory bus, in lockstep.
template <class T>
CaseResult runTyped(const Scenario& sc, LawKind law, ScalarKind scalar, IFrameTap* tap) {
  // Deep enough for the first instant: a whole mission of kMaxSegments (8 frames each), its
  // start, the arm and a navigation sample.
  hal::MemoryCanBus<2, 256> bus;
  std::uint64_t now_us = 0;
  // The tap sees what each node sent, before any fault: the plant's frames as it sends them
  // (below), the controller's through its port. Replaying such a log with the same scenario
  // (auv-replay) injects the same faults again and gives the same commands.
  hal::ICanBus& plant_port = bus.endpoint(0);
  TappedBus ctl_port(bus.endpoint(1), tap, now_us);
  app::TaskStore<T> store(taskConfigFromScenario<T>(sc, law));
  app::ControlTask<T> task(ctl_port, store);
  PlantNode node(sc);
  // The supervisor arms the controller with the first sample and sends its heartbeat
  // (docs/supervision.md): its frames follow each instant's navigation frames.
  SupervisorNode supervisor(supervisorPlanOf(sc));
  if (!task.start(0)) {
    CaseResult failed = node.result(law, scalar);
    failed.status = RunStatus::kStartFailed;
    return failed;
  }
  const std::uint64_t period_us = static_cast<std::uint64_t>(std::lround(sc.control_period_s * 1e6));
  // Faults sit between the nodes: on the navigation frames before the controller's port, on the
  // thruster commands after the plant's (docs/faults.md). Without a plan, frames pass untouched.
  FaultInjector faults(sc.faults, period_us);
  FaultMonitor monitor(faults, period_us);
  std::vector<CanFrame> nav, sent_cmd, cmd, sup;
  std::vector<ControllerState> states;
  states.reserve(static_cast<std::size_t>(node.steps()) + 1);
  while (!node.finished()) {
    const long k = node.sampleIndex();
    now_us = static_cast<std::uint64_t>(k) * period_us;
    CanFrame frames[proto::kNavFrameCount];
    node.sensorFrames(frames);
    if (tap != nullptr)
      for (const CanFrame& f : frames) tap->onFrame(now_us, f);
    nav.clear();
    faults.apply(FaultDirection::kNav, now_us, frames, proto::kNavFrameCount, nav);
    for (const CanFrame& f : nav) (void)plant_port.push(now_us + period_us, f);
    sup.clear();
    supervisor.frames(now_us, sup);
    for (const CanFrame& f : sup) {
      if (tap != nullptr) tap->onFrame(now_us, f);
      (void)plant_port.push(now_us + period_us, f);
    }
    CanFrame f;
    while (ctl_port.pop(f) == hal::PopResult::Received) {
      if (task.onFrame(f, now_us)) monitor.onControllerStep(k, task.lastStep().step, task.stepsRun());
    }
    task.onTick(now_us);
    sent_cmd.clear();
    cmd.clear();
    while (plant_port.pop(f) == hal::PopResult::Received) {
      monitor.onControllerFrame(k, f);
      supervisor.onFrame(f);
      if (inFaultDirection(FaultDirection::kCmd, f)) sent_cmd.push_back(f);
      else node.onFrame(f);
    }
    faults.apply(FaultDirection::kCmd, now_us, sent_cmd.data(), sent_cmd.size(), cmd);
    for (const CanFrame& c : cmd) node.onFrame(c);
    monitor.endPeriod(k, node.commandsForCurrentSample());
    states.push_back(controllerState(task.controller()));
    node.advance();
  }
  CaseResult r = node.result(law, scalar);
  // One state per advance(), so per row: the row of t_k gets the state after the step of t_k.
  for (std::size_t i = 0; i < r.rows.size() && i < states.size(); ++i) {
    SampleRow& row = r.rows[i];
    const ControllerState& c = states[i];
    row.z1 = c.z1;
    row.z2 = c.z2;
    row.z3 = c.z3;
    row.sigma = c.sigma;
    row.u_virtual = c.u_virtual;
  }
  r.controller_recorded = states.size() == r.rows.size();
  if (!sc.faults.empty()) r.fault_json = monitor.jsonFields(r.rows);
  return r;
}

}  // namespace

CaseResult runCase(const Scenario& sc, LawKind law, ScalarKind scalar, IFrameTap* tap) {
  switch (scalar) {
    case ScalarKind::kDouble: return runTyped<double>(sc, law, scalar, tap);
    case ScalarKind::kFloat: return runTyped<float>(sc, law, scalar, tap);
    case ScalarKind::kFixed: break;
  }
  return runTyped<Q16_16>(sc, law, scalar, tap);
}

ObserverFigures observerFigures(const CaseResult& r, double from_s) {
  ObserverFigures o;
  o.from_s = from_s;
  std::array<double, 5> sw{}, sw3{}, sf3{};
  for (const SampleRow& row : r.rows) {
    if (row.t_s < from_s) continue;
    ++o.samples;
    for (std::size_t c = 0; c < 5; ++c) {
      sw[c] += row.w[c] * row.w[c];
      sw3[c] += (row.z3[c] - row.w[c]) * (row.z3[c] - row.w[c]);
      sf3[c] += (row.z3[c] - row.f_total[c]) * (row.z3[c] - row.f_total[c]);
    }
  }
  const double n = static_cast<double>(o.samples);
  const bool known = o.samples > 0 && r.controller_recorded;
  for (std::size_t c = 0; c < 5; ++c) {
    o.rms_w[c] = o.samples > 0 ? std::sqrt(sw[c] / n) : std::nan("");
    o.rms_z3_minus_w[c] = known ? std::sqrt(sw3[c] / n) : std::nan("");
    o.rms_z3_minus_f[c] = known ? std::sqrt(sf3[c] / n) : std::nan("");
  }
  return o;
}

bool writeCsv(const CaseResult& r, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f,
               "t_s,x_m,y_m,z_m,theta_rad,psi_rad,xd_m,yd_m,zd_m,thetad_rad,psid_rad,"
               "tau_u_N,tau_v_N,tau_w_N,tau_q_Nm,tau_r_Nm,E_m,status");
  for (std::size_t i = 0; i < kNumThrusters; ++i) std::fprintf(f, ",thr%zu_pct", i);
  for (std::size_t c = 0; c < 5; ++c) {
    const char* n = kChannelNames[c];
    const char* p = c < 3 ? "m" : "rad";  // the channel's coordinate unit
    std::fprintf(f, ",z1_%s_%s,z2_%s_%s_s,z3_%s_%s_s2,sigma_%s_%s,U_%s_%s_s2,w_%s_%s_s2,f_%s_%s_s2", n, p, n, p,
                 n, p, n, p, n, p, n, p, n, p);
  }
  std::fputc('\n', f);
  for (const SampleRow& w : r.rows) {
    std::fprintf(f, "%.3f", w.t_s);
    for (double v : w.eta) std::fprintf(f, ",%.17g", v);
    for (double v : w.ref) std::fprintf(f, ",%.17g", v);
    for (double v : w.tau) std::fprintf(f, ",%.17g", v);
    std::fprintf(f, ",%.17g,%u", w.e_m, w.status);
    for (double v : w.cmd_pct) std::fprintf(f, ",%.17g", v);
    // The controller's columns are NaN where it ran in another process (auv-plant).
    const double none = std::nan("");
    const bool own = r.controller_recorded;
    for (std::size_t c = 0; c < 5; ++c) {
      const double cols[7] = {own ? w.z1[c] : none,    own ? w.z2[c] : none, own ? w.z3[c] : none,
                              own ? w.sigma[c] : none, own ? w.u_virtual[c] : none, w.w[c], w.f_total[c]};
      for (double v : cols) std::fprintf(f, std::isnan(v) ? ",nan" : ",%.17g", v);  // never glibc's "-nan"
    }
    std::fputc('\n', f);
  }
  return std::fclose(f) == 0;
}

}  // namespace auv::sim
