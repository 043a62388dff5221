#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Runs every program in tools/ (*.py, *.sh, executables without a suffix) with --help and checks that the usage is clean:
exit 0, nothing on stderr (no import noise), a usage text on stdout, and no line of the file's
own bookkeeping (the SPDX line, a shell command after the usage comment).

usage: check_tools_help.py TOOLS_DIR
"""
import os
import subprocess
import sys


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        print(__doc__, file=sys.stderr)
        return 2
    def is_tool(n):
        p = os.path.join(sys.argv[1], n)
        # *.py, *.sh, and programs without a suffix (auv-log, auv-supervise): executable files
        return os.path.isfile(p) and (n.endswith((".py", ".sh")) or ("." not in n and os.access(p, os.X_OK)))

    tools = sorted(os.path.join(sys.argv[1], n) for n in os.listdir(sys.argv[1]) if is_tool(n))
    failures = []
    for t in tools:
        try:
            r = subprocess.run([t, "--help"], capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as e:
            failures.append(f"{t} --help: {e}")
            continue
        lines = r.stdout.splitlines()
        if r.returncode != 0:
            failures.append(f"{t} --help: exit {r.returncode}")
        if r.stderr:
            failures.append(f"{t} --help: stderr {r.stderr.splitlines()[0]!r}")
        if len(lines) < 2:
            failures.append(f"{t} --help: {len(lines)} line(s) of usage")
        for line in lines:
            if "SPDX-License-Identifier" in line or line.startswith(("set -", "cd ", "import ")):
                failures.append(f"{t} --help: stray line {line!r}")
    for f in failures:
        print("FAIL:", f)
    print(f"check_tools_help: {len(tools)} tools, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
