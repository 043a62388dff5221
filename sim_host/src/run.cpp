#include "auv/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "auv/core/paper_params.hpp"
#include "auv/sim/plant.hpp"

namespace auv::sim {

const char* scalarName(ScalarKind s) { return s == ScalarKind::kDouble ? "double" : "float"; }
const char* lawName(LawKind l) { return l == LawKind::kNtsm ? "ntsm" : "ladrc"; }

bool parseScalar(const std::string& s, ScalarKind& out) {
  if (s == "double") out = ScalarKind::kDouble;
  else if (s == "float") out = ScalarKind::kFloat;
  else return false;
  return true;
}

bool parseLaw(const std::string& s, LawKind& out) {
  if (s == "ntsm") out = LawKind::kNtsm;
  else if (s == "ladrc") out = LawKind::kLadrc;
  else return false;
  return true;
}

namespace {

double wrapToPi(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

template <class T>
CaseResult runTyped(const Scenario& sc, LawKind law, ScalarKind scalar) {
  using M = Math<T>;
  ControllerConfig<T> cfg = paperControllerConfig<T>(law);
  cfg.period_s = M::fromDouble(sc.control_period_s);
  cfg.observer_bw_rad_s = M::fromDouble(sc.observer_bandwidth_rad_s);
  for (std::size_t i = 0; i < kNumChannels; ++i) {
    const Tuning::Ntsm& n = sc.tuning.ntsm[i];
    cfg.ntsm[i] = {M::fromDouble(n.beta), M::fromDouble(n.lambda), M::fromDouble(n.j),
                   M::fromDouble(n.sigma)};
    cfg.ladrc[i] = {M::fromDouble(sc.tuning.ladrc_bandwidth_rad_s), sc.tuning.ladrc_feed_rate,
                    sc.tuning.ladrc_feed_accel};
  }
  TrackingController<T> ctl(cfg);

  const HelixParams<T> hp{M::fromDouble(sc.ref_center_x_m), M::fromDouble(sc.ref_center_y_m),
                          M::fromDouble(sc.ref_radius_m),   M::fromDouble(sc.ref_rate_rad_s),
                          M::fromDouble(sc.ref_z0_m),       M::fromDouble(sc.ref_descent_m_s),
                          M::fromDouble(sc.ref_pitch_rad),  M::fromDouble(sc.ref_yaw0_rad),
                          M::fromDouble(sc.ref_yaw_rate_rad_s)};
  const HelixTrajectory<T> traj(hp);
  // The double reference is the truth against which E is measured, whatever the scalar.
  const HelixTrajectory<double> truth(HelixParams<double>{
      sc.ref_center_x_m, sc.ref_center_y_m, sc.ref_radius_m, sc.ref_rate_rad_s, sc.ref_z0_m,
      sc.ref_descent_m_s, sc.ref_pitch_rad, sc.ref_yaw0_rad, sc.ref_yaw_rate_rad_s});

  Plant plant(sc.plant, sc.environment);
  PlantState s = sc.initial;
  const double h = sc.control_period_s;
  const long steps = std::lround(sc.duration_s / h);
  const long sub = std::lround(h / sc.plant_step_s);
  const double dt = h / static_cast<double>(sub);

  CaseResult res{sc.name, law, scalar, {}, {}};
  res.rows.reserve(static_cast<std::size_t>(steps) + 1);
  std::vector<double> ts, es;
  double max_fine = 0;  // E at every plant step, not only at the control instants
  ts.reserve(res.rows.capacity());
  es.reserve(res.rows.capacity());
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    const Measurement<T> meas{M::fromDouble(s.eta[0]), M::fromDouble(s.eta[1]),
                              M::fromDouble(s.eta[2]), M::fromDouble(s.eta[3]),
                              M::fromDouble(wrapToPi(s.eta[4]))};
    const ControlOutput<T> out = ctl.update(meas, traj.sample(M::fromDouble(t)));
    const ReferenceSample<double> ref = truth.sample(t);
    SampleRow row{};
    row.t_s = t;
    for (int i = 0; i < 5; ++i) {
      row.eta[static_cast<std::size_t>(i)] = s.eta[static_cast<std::size_t>(i)];
      row.ref[static_cast<std::size_t>(i)] = ref.r(i);
      row.tau[static_cast<std::size_t>(i)] = M::toDouble(out.tau(i));
    }
    row.ref_rate = {ref.rd(0), ref.rd(1), ref.rd(2)};
    const double ex = s.eta[0] - ref.r(0), ey = s.eta[1] - ref.r(1), ez = s.eta[2] - ref.r(2);
    row.e_m = std::sqrt(ex * ex + ey * ey + ez * ez);
    row.status = out.status;
    res.rows.push_back(row);
    ts.push_back(t);
    es.push_back(row.e_m);
    if (k == steps) break;
    for (long j = 0; j < sub; ++j) {
      const double tj = t + static_cast<double>(j) * dt;
      plant.stepRk4(tj, dt, row.tau, s);
      if (tj + dt >= sc.window_start_s) {
        const ReferenceSample<double> rj = truth.sample(tj + dt);
        const double dx = s.eta[0] - rj.r(0), dy = s.eta[1] - rj.r(1), dz = s.eta[2] - rj.r(2);
        max_fine = std::max(max_fine, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
  }
  res.metrics = computeMetrics(ts, es, sc.window_start_s, sc.converge_threshold_m);
  res.metrics.max_fine_m = std::max(max_fine, res.metrics.max_m);
  return res;
}

}  // namespace

CaseResult runCase(const Scenario& sc, LawKind law, ScalarKind scalar) {
  return scalar == ScalarKind::kDouble ? runTyped<double>(sc, law, scalar)
                                       : runTyped<float>(sc, law, scalar);
}

bool writeCsv(const CaseResult& r, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f,
               "t_s,x_m,y_m,z_m,theta_rad,psi_rad,xd_m,yd_m,zd_m,thetad_rad,psid_rad,"
               "tau_u_N,tau_v_N,tau_w_N,tau_q_Nm,tau_r_Nm,E_m,status\n");
  for (const SampleRow& w : r.rows) {
    std::fprintf(f, "%.3f", w.t_s);
    for (double v : w.eta) std::fprintf(f, ",%.17g", v);
    for (double v : w.ref) std::fprintf(f, ",%.17g", v);
    for (double v : w.tau) std::fprintf(f, ",%.17g", v);
    std::fprintf(f, ",%.17g,%u\n", w.e_m, w.status);
  }
  return std::fclose(f) == 0;
}

}  // namespace auv::sim
