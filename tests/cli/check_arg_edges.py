#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The command-line parsing the host programs share (sim_host/include/auv/sim/cli.hpp, ArgCursor)
at its edges: a flag given last without its value, and a positive-number flag given 0, a
negative number, a non-number, inf or trailing text, must each give one clear error line and
exit 2 (never a crash or a default); a positive value just above 0 is accepted.

  check_arg_edges.py AUV_SIM AUV_PLANT AUV_REPLAY

Exit 0 pass, 1 fail, 2 usage.
"""
import subprocess
import sys

FAILURES = []


def expect(ok, what):
    if not ok:
        FAILURES.append(what)
        print("FAIL:", what)


def run(prog, args):
    return subprocess.run([prog] + args, capture_output=True, text=True, timeout=60)


def check_rejected(prog, args, needle):
    p = run(prog, args)
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    expect(p.returncode == 2, f"{prog} {' '.join(args)}: exit 2 (got {p.returncode})")
    expect(len(lines) == 1 and needle in lines[0],
           f"{prog} {' '.join(args)}: one error line containing '{needle}' (got {lines!r})")


def main(argv):
    if len(argv) != 4 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 and argv[1] in ("-h", "--help") else 2
    sim, plant, replay = argv[1:4]
    for flag in ("--scalar", "--controller", "--out"):
        check_rejected(sim, [flag], "needs a value")
    check_rejected(plant, ["--rate-hz"], "needs a value")
    for prog, flag in ((plant, "--rate-hz"), (plant, "--duration"), (replay, "--rate-hz")):
        for bad in ("0", "-1", "x", "inf", "5s", ""):
            check_rejected(prog, [flag, bad], "needs a positive number")
    # A tiny positive value passes the flag's check: whatever the program says next, it is not
    # the positive-number error.
    p = run(replay, ["--rate-hz", "1e-9", "--help"])
    expect("needs a positive number" not in p.stderr, f"{replay} --rate-hz 1e-9 is accepted")
    print("OK" if not FAILURES else f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
