#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Checks which GCC call-graph files (.ci) tools/stack-usage.py's --ci-dir cross-check reads, on
a scratch folder: with link-time optimisation the image's own partitions only (two images'
partitions side by side are not mixed), without it every .ci file under the folder; and that a
frame size is parsed from a node line.

usage: check_stack_usage_ci.py STACK_USAGE_PY
"""
import importlib.util
import os
import sys
import tempfile


def node(name, size):
    return 'node: { title: "u.c:%s" label: "%s\\nu.c:1:1\\n%d bytes (static)" }\n' % (name, name, size)


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    spec = importlib.util.spec_from_file_location("stack_usage", sys.argv[1])
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    failures = []
    with tempfile.TemporaryDirectory() as d:
        files = {
            "a.elf.ltrans0.ltrans.ci": node("_Z1fv", 16),
            "a.elf.ltrans1.ltrans.ci": node("_Z1gv", 24),
            "a-libm.elf.ltrans0.ltrans.ci": node("_Z1fv", 40),
        }
        for fn, text in files.items():
            with open(os.path.join(d, fn), "w") as f:
                f.write(text)
        got = [os.path.basename(p) for p in tool.ci_files(d, "/somewhere/a.elf")]
        if got != ["a.elf.ltrans0.ltrans.ci", "a.elf.ltrans1.ltrans.ci"]:
            failures.append("a.elf: read %s" % got)
        got = [os.path.basename(p) for p in tool.ci_files(d, "a-libm.elf")]
        if got != ["a-libm.elf.ltrans0.ltrans.ci"]:
            failures.append("a-libm.elf: read %s" % got)
        sizes = tool.read_ci(d, "a.elf")
        if sizes.get("_Z1fv", (None,))[0] != 16 or sizes.get("_Z1gv", (None,))[0] != 24:
            failures.append("a.elf sizes %s" % sizes)
        if tool.read_ci(d, "a-libm.elf").get("_Z1fv", (None,))[0] != 40:
            failures.append("a-libm.elf: f's frame is not its own")
        # Without partitions of the image (no link-time optimisation): every .ci under the folder.
        sub = os.path.join(d, "CMakeFiles", "x.dir")
        os.makedirs(sub)
        with open(os.path.join(sub, "obj.cpp.ci"), "w") as f:
            f.write(node("_Z1hv", 8))
        got = sorted(os.path.basename(p) for p in tool.ci_files(d, "other.elf"))
        if got != sorted(list(files) + ["obj.cpp.ci"]):
            failures.append("other.elf: read %s" % got)
    for f in failures:
        print("check_stack_usage_ci: FAIL " + f)
    if not failures:
        print("check_stack_usage_ci: pass (partitions of the image only; every file without)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
