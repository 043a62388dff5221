#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""auv-sweep on a short campaign (small.sweep, 5 s runs, keys the parser has today):

  * the same campaign twice, and with --jobs 1 and --jobs 2, gives byte-identical JSON lines;
  * the outputs of --seeds 0:2 and --seeds 2:5, concatenated, equal the whole campaign's;
  * draws are paired: a seed index draws the same values for every controller and sweep point,
    each within its distribution's support, and the scale spread scales the base value;
  * the summary, recomputed here from the JSON lines (nearest rank), equals both --summary's
    and `summarize --json`'s;
  * one run, rebuilt by `auv-sweep scenario` and run by auv-sim, gives the same figures;
  * bad input (campaign, option, runs file) exits 2 with one line naming file:line;
  * tools/plot_sweep.py draws its three figures from the runs, and refuses a malformed file.

  check_sweep.py AUV_SWEEP AUV_SIM TEST_DIR WORKDIR
"""
import json
import math
import re
import subprocess
import sys
from pathlib import Path

FAILS = []


def check(cond, what):
    if not cond:
        FAILS.append(what)
        print("FAIL:", what)


def run(cmd, expect=0):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=300)
    if r.returncode != expect:
        raise RuntimeError(f"{cmd}: exit {r.returncode}, expected {expect}: {r.stderr[-400:]}")
    return r


def nearest_rank(values, p):
    if not values:
        return None
    v = sorted(values)
    rank = max(1, min(len(v), math.ceil(p * len(v) / 100)))
    x = v[rank - 1]
    return None if math.isinf(x) else x


def stat(values):
    return {"median": nearest_rank(values, 50), "p95": nearest_rank(values, 95), "worst": nearest_rank(values, 100)}


def summary_of(lines):
    groups = {}
    order = []
    for r in lines:
        key = (r["condition"], json.dumps(r["point"], sort_keys=False), r["controller"])
        if key not in groups:
            groups[key] = {"rec": [], "condition": r["condition"], "point": r["point"], "controller": r["controller"]}
            order.append(key)
        groups[key]["rec"].append(r)
    out = []
    inf = float("inf")
    for key in order:
        g = groups[key]
        ok = [r for r in g["rec"] if r["status"] == "ok"]
        fin = lambda x: inf if x is None else x
        conv = [inf if r["converge_s"] is None else r["converge_s"] for r in ok]
        cs = stat(conv)
        cs["never"] = sum(1 for r in ok if r["converge_s"] is None)
        out.append({"condition": g["condition"], "point": g["point"], "controller": g["controller"],
                    "count": len(g["rec"]), "failures": len(g["rec"]) - len(ok),
                    "avg_m": stat([fin(r["avg_m"]) for r in ok]), "max_m": stat([fin(r["max_m"]) for r in ok]),
                    "converge_s": cs,
                    "tv_total_pct": stat([fin(sum(r["tv_pct"])) for r in ok]),
                    "sat_total_s": stat([fin(r["sat_total_s"]) for r in ok])})
    return {"percentile_rule": "nearest-rank", "percentiles": [50, 95], "groups": out}


def expect_bad(sweep, work, name, text, args=(), line=None, what=""):
    p = work / f"{name}.sweep"
    p.write_text(text)
    r = subprocess.run([str(sweep), "--quiet", *args, str(p)], capture_output=True, text=True, timeout=60)
    err = r.stderr.strip()
    check(r.returncode == 2, f"{name}: exit {r.returncode}, expected 2 ({err})")
    check(len(err.splitlines()) == 1, f"{name}: not one error line: {err!r}")
    check(r.stdout == "", f"{name}: wrote runs before failing")
    if line is not None:
        check(f"{p}:{line}:" in err, f"{name}: error does not name {p.name}:{line}: {err}")
    check(what in err, f"{name}: error does not say '{what}': {err}")


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    sweep, sim, test_dir, work = Path(argv[0]), Path(argv[1]), Path(argv[2]), Path(argv[3])
    work.mkdir(parents=True, exist_ok=True)
    camp = test_dir / "small.sweep"

    # Determinism.
    a = run([sweep, "--quiet", "--jobs", "1", camp]).stdout
    b = run([sweep, "--quiet", "--jobs", "1", camp]).stdout
    c = run([sweep, "--quiet", "--jobs", "2", "--out", work / "runs.jsonl", "--summary", work / "summary.json",
             camp]).stdout
    check(c == "", "--out: JSON lines also on stdout")
    whole = (work / "runs.jsonl").read_text()
    check(a == b, "the same campaign twice differs")
    check(a == whole, "--jobs 1 and --jobs 2 differ")
    lines = [json.loads(x) for x in whole.splitlines()]
    # 5 seeds x (1 condition + 1 condition of 2 points) x 2 controllers.
    check(len(lines) == 5 * 3 * 2, f"{len(lines)} runs, expected 30")
    part1 = run([sweep, "--quiet", "--seeds", "0:2", camp]).stdout
    part2 = run([sweep, "--quiet", "--jobs", "2", "--seeds", "2:5", camp]).stdout
    check(part1 + part2 == whole, "--seeds 0:2 + 2:5 is not the whole campaign")
    check(part1 and part2, "a seed range gave no runs")

    # Pairing and supports.
    base = {}
    for line in (test_dir / "../../sim_host/scenarios/paper-disturbed.scn").read_text().splitlines():
        m = re.match(r"\s*([\w.]+)\s*=\s*([^#]+)", line)
        if m:
            base[m.group(1)] = m.group(2).strip()
    draws = {}
    for r in lines:
        check(r["status"] == "ok", f"run failed: {r}")
        key = (r["condition"], r["seed_index"])
        draws.setdefault(key, (r["seed"], r["drawn"]))
        check(draws[key] == (r["seed"], r["drawn"]), f"draws not paired for {key}: {r}")
        d = r["drawn"]
        if r["condition"] == "offsets":
            check(-2 <= d["initial.x_m"] < 2 and -2 <= d["initial.y_m"] < 2, f"uniform out of support: {d}")
            check(abs(d["current.north_m_s"] - 0.25) < 0.1 * 6, f"normal draw 6 sigma off: {d}")
        else:
            f = d["thrusters.max_force_n"] / 4000.0  # the parser's default limit (paper-disturbed sets none)
            check("thrusters.max_force_n" not in base and 0.05 <= f < 0.1, f"scale factor {f} outside [0.05, 0.1)")
            check(r["point"]["observer_bandwidth_rad_s"] in (3, 30), f"sweep point {r['point']}")
        check(len(r["tv_pct"]) == 6 and abs(sum(r["tv_pct"]) - r["tv_total_pct"]) <= 1e-9 * (1 + r["tv_total_pct"]),
              f"tv_total_pct is not the sum: {r}")
    seeds = {v[0] for v in draws.values()}
    check(len(seeds) == len(draws), "two (condition, seed index) pairs share a seed")
    weak = [r for r in lines if r["condition"] == "weak" and r["controller"] == "ntsm"]
    check(any(r["sat_total_s"] > 0 for r in weak), "the weak-thruster condition never saturates")
    acts = {r["point"]["observer_bandwidth_rad_s"]: r["tv_total_pct"] for r in weak if r["seed_index"] == 0}
    check(acts[3] != acts[30], "the bandwidth sweep does not change the thrust activity")

    # The summary, three ways.
    mine = summary_of(lines)
    theirs = json.loads((work / "summary.json").read_text())
    check(mine == theirs, f"--summary differs from the recomputed summary:\n{theirs}\n{mine}")
    s = run([sweep, "summarize", "--json", "-", work / "runs.jsonl"]).stdout
    check(json.loads(s) == mine, "summarize --json differs from the recomputed summary")
    table = run([sweep, "summarize", work / "runs.jsonl"]).stdout
    check(len(table.splitlines()) == 2 + len(mine["groups"]) + 1, f"summary table: {table}")

    # A run reproduced from its JSON line: auv-sweep scenario + auv-sim.
    r0 = next(r for r in lines if r["condition"] == "weak" and r["seed_index"] == 3 and r["controller"] == "ladrc"
              and r["point"]["observer_bandwidth_rad_s"] == 30)
    check(r0["point_index"] == 1, f"the point of 30 rad/s is not index 1: {r0}")
    scn = run([sweep, "scenario", camp, r0["condition"], r0["seed_index"], r0["point_index"]]).stdout
    for k, v in r0["drawn"].items():
        check(re.search(rf"^{re.escape(k)} = (\S+)$", scn, re.M) and
              float(re.search(rf"^{re.escape(k)} = (\S+)$", scn, re.M).group(1)) == v,
              f"scenario text lacks {k} = {v}")
    (work / "one.scn").write_text(scn)
    j = json.loads(run([sim, "--controller", "ladrc", "--json", "--no-plots", "--out", work / "sim",
                        work / "one.scn"]).stdout.strip().splitlines()[-1])
    # auv-sim prints 9 significant digits: equal to 1e-8 relative.
    same = all(abs(j[k] - r0[k]) <= 1e-8 * abs(r0[k]) for k in ("avg_m", "max_m"))
    check(same and j["converge_s"] == r0["converge_s"], f"auv-sim {j} differs from the sweep's {r0}")

    # Bad input: exit 2, one line naming the file and line.
    head = f"base = {test_dir.resolve()}/../../sim_host/scenarios/paper-disturbed.scn\nseeds = 2\ncampaign_seed = 1\n"
    expect_bad(sweep, work, "bad_value", head + "set duration_s = 5\nset duration_s_x = 1\n", line=5, what="unknown key")
    expect_bad(sweep, work, "bad_range", head + "\n[condition c]\nset observer_bandwidth_rad_s = -3\n", line=6,
               what="must be > 0")
    expect_bad(sweep, work, "bad_draw", head + "spread thrusters.max_force_n = uniform -100 -1\n", line=4,
               what="must be > 0")
    expect_bad(sweep, work, "bad_dist", head + "spread initial.x_m = gauss 0 1\n", line=4, what="distribution")
    expect_bad(sweep, work, "bad_dup", head + "[condition c]\nset duration_s = 5\nspread duration_s = uniform 1 2\n",
               line=6, what="already given")
    expect_bad(sweep, work, "bad_line", head + "what is this\n", line=4, what="expected")
    expect_bad(sweep, work, "bad_seeds", head.replace("seeds = 2", "seeds = two"), line=2, what="seeds")
    expect_bad(sweep, work, "bad_base", head.replace("paper-disturbed.scn", "none.scn"), line=1, what="none.scn")
    expect_bad(sweep, work, "bad_range_opt", head, args=("--seeds", "1:3"), what="--seeds")
    expect_bad(sweep, work, "bad_jobs", head, args=("--jobs", "0"), what="--jobs")
    (work / "bad.jsonl").write_text(whole.splitlines()[0] + "\n{\"condition\": 1}\n")
    r = subprocess.run([str(sweep), "summarize", str(work / "bad.jsonl")], capture_output=True, text=True, timeout=60)
    check(r.returncode == 2 and f"{work / 'bad.jsonl'}:2:" in r.stderr, f"bad runs file: {r.returncode} {r.stderr}")
    # The figures: two box plots and, the campaign having a sweep, the trade-off curve.
    plot = test_dir / "../../tools/plot_sweep.py"
    figs = work / "figures"
    figs.mkdir(exist_ok=True)
    run(["/usr/bin/python3", plot, "--out", figs, "--name", "small", work / "runs.jsonl"])
    for suffix in ("error", "activity", "tradeoff"):
        f = figs / f"small_{suffix}.png"
        check(f.is_file() and f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f"{f.name} not written")
    r = subprocess.run(["/usr/bin/python3", str(plot), "--out", str(figs), "--name", "bad", str(work / "bad.jsonl")],
                       capture_output=True, text=True, timeout=120)
    check(r.returncode == 2 and "bad.jsonl:2:" in r.stderr, f"plot_sweep.py on a bad file: {r.returncode} {r.stderr}")
    h = run([sweep, "--help"]).stdout
    check("usage: auv-sweep" in h and "--seeds A:B" in h, "--help")

    print(f"{len(lines)} runs checked; {len(FAILS)} failures")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
