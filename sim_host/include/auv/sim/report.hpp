// SPDX-License-Identifier: Apache-2.0
// What auv-sim and auv-plant print and record about a case: the one-line JSON object (so both
// programs give byte-identical figures for the same run), and the in-process lockstep run with a
// candump -L log of every frame that crossed the in-memory bus (for auv-replay).
#pragma once

#include <string>
#include <vector>

#include "auv/sim/run.hpp"
#include "auv/sim/scenario.hpp"

namespace auv::sim {

/// The case as one JSON object, without a newline: keys scenario, controller, scalar, max_m,
/// min_m, avg_m, converge_s (null if never), window_start_s, samples_in_window,
/// max_between_samples_m, then the fault metrics (r.fault_json, with a fault plan only), then
/// extra_fields verbatim (each ", \"key\": value").
std::string caseJson(const CaseResult& r, const std::string& extra_fields = "");

/// caseJson() and a newline on stdout.
void printJson(const CaseResult& r);

/// The terminal table's footer line: how the metrics were taken, with each scenario's own
/// window start (s) and convergence threshold (m). Ends with a newline.
std::string metricsFooter(const std::vector<Scenario>& scenarios);

/// The options that tell tools/plot_case.py the scenario's metrics window and threshold and
/// where the observer figures start (" --window-start S --threshold M --observer-from S"), so
/// that the figures label what the JSON and the summary report.
std::string plotMetricsOptions(const Scenario& sc);

/// The terminal table of the observers: per case that ran (status ok) and per channel, the RMS
/// over t >= kObserverFiguresFromS of the plant's disturbance w, of z3 - w and of z3 - (f + w)
/// (observerFigures(); docs/usage.md "Observer columns"). Empty if no case ran. Each line ends
/// with a newline.
std::string observerTable(const std::vector<CaseResult>& results);

/// runCase() that also writes every frame pushed on the in-memory bus, by the plant node and by
/// the control task, to log_path in candump -L format (interface iface, a valid Linux interface
/// name, so that `canplayer -I log` replays it onto that bus; timestamp = the sample's lockstep
/// time from 0, which canplayer replays at the recorded spacing). Same frames, same order of
/// calls and same result as runCase(). log_ok is false if the log could not be written (the
/// run still happens).
CaseResult runCaseLogged(const Scenario& sc, LawKind law, ScalarKind scalar, const std::string& log_path,
                         bool& log_ok, const std::string& iface = "mem0");

}  // namespace auv::sim
