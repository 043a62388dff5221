#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Input handling of the host programs around the control task (auv-replay, auv-ctl, auv-plant)
and of auv-bench's one option:
a directory, a device or a FIFO as the scenario or the log, a log line over the length cap, a
scenario value the chosen --scalar cannot hold, and a --rate-hz period outside the simulator's
limits are each one error line and exit 2, never a hang (every run has a timeout) and never a run.
auv-ctl and auv-plant check their inputs before they open the CAN interface, so no vcan is needed.

usage: check_host_inputs.py WORKDIR AUV_REPLAY AUV_BENCH [AUV_CTL AUV_PLANT]
"""
import os
import subprocess
import sys

failures = []


def expect(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what)
    if not cond:
        failures.append(what)


def bad_input(prog, args, must_contain):
    name = os.path.basename(prog)
    try:
        p = subprocess.run([prog] + args, capture_output=True, text=True, timeout=20)
        rc, err = p.returncode, p.stderr.strip().splitlines()
    except subprocess.TimeoutExpired:
        rc, err = None, ["(hung: killed after 20 s)"]
    expect(rc == 2 and len(err) == 1 and err[0].startswith(name + ": error:") and must_contain in err[0],
           f"{name} {' '.join(args)}: exit 2, one error line with '{must_contain}' (got {rc}: {err})")


def main():
    if len(sys.argv) not in (4, 6):
        print(__doc__)
        return 2
    work, replay, bench = sys.argv[1:4]
    others = sys.argv[4:6]
    os.makedirs(work, exist_ok=True)
    fifo = os.path.join(work, "fifo")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    long_line = os.path.join(work, "long.log")
    with open(long_line, "w") as f:
        f.write("a" * 100000 + "\n")
    log = os.path.join(work, "ok.log")
    with open(log, "w") as f:
        f.write("(0.000000) mem0 123#00\n")
    fixed_bad = os.path.join(work, "force.scn")
    with open(fixed_bad, "w") as f:
        f.write("thrusters.max_force_n = 1e9\n")

    for path in (work, "/dev/zero", "/dev/null", fifo):
        bad_input(replay, ["--log", path], "regular file")
        bad_input(replay, ["--log", log, "--scenario", path], "regular file")
    bad_input(replay, ["--log", long_line], "longer than")
    bad_input(replay, ["--log", log, "--scalar", "fixed", "--scenario", fixed_bad], "thrusters.max_force_n")
    for v in ("5x", "0", "x"):
        bad_input(bench, ["--repeats", v], "--repeats")
    bad_input(bench, ["--repeats"], "--repeats")
    for prog in others:
        for path in (work, "/dev/zero", fifo):
            bad_input(prog, ["--can", "vcan-none", "--scenario", path], "regular file")
        bad_input(prog, ["--can", "vcan-none", "--scalar", "fixed", "--scenario", fixed_bad],
                  "thrusters.max_force_n")
        # 500 Hz is 2 ms: whole multiple of the 1 ms plant step, but below the Q16.16 observer limit.
        bad_input(prog, ["--can", "vcan-none", "--scalar", "fixed", "--rate-hz", "500"], "control_period_s")
        bad_input(prog, ["--can", "vcan-none", "--rate-hz", "0.5"], "control_period_s")

    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
