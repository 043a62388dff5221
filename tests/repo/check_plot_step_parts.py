#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""tools/plot-step-parts.py on figures made by tools/lib/step_parts.summary(), as
tools/insn-profile.py --json writes them: the picture holds every part's name and every "now"
figure (an SVG with its text as text), a PNG is a PNG, and bad input is exit 2 with one line on
stderr, never a traceback. Also insn-profile.py's --json without --parts.

    check_plot_step_parts.py TOOLS_DIR
"""
import collections
import json
import os
import subprocess
import sys
import tempfile

tools = os.path.abspath(sys.argv[1])
sys.path.insert(0, os.path.join(tools, "lib"))
import step_parts  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL: " + what)


def plot(*args):
    return subprocess.run(["/usr/bin/python3", os.path.join(tools, "plot-step-parts.py")] + list(args),
                          capture_output=True, text=True)


with tempfile.TemporaryDirectory() as d:
    # Per-part counts over 4 intervals, distinct per target so that each panel's figures are
    # its own; None is the unattributed share.
    files = {}
    for target, base in (("m4f", 1000), ("m3", 3000)):
        counts = collections.Counter({k: 4 * (base + 37 * k) for k in range(len(step_parts.PARTS))})
        counts[None] = 4 * 5
        s = step_parts.summary(counts, 4, target)
        check(s["total"] == sum(base + 37 * k for k in range(len(step_parts.PARTS))) + 5,
              "%s: summary total" % target)
        check(s["issue_total"] == list(step_parts.ISSUE[target]["total"]), "%s: issue total" % target)
        check([p["today"] for p in s["parts"]] == step_parts.ISSUE[target]["today"], "%s: today column" % target)
        files[target] = os.path.join(d, target + ".json")
        with open(files[target], "w") as f:
            json.dump(s, f)
    none = step_parts.summary(collections.Counter({0: 10}), 1, "none")
    check(none["issue_total"] is None and none["parts"][0]["today"] is None, "none: no issue columns")
    files["none"] = os.path.join(d, "none.json")
    with open(files["none"], "w") as f:
        json.dump(none, f)

    svg = os.path.join(d, "parts.svg")
    r = plot("--out", svg, files["m4f"], files["m3"])
    check(r.returncode == 0, "two panels: exit 0 (%s)" % r.stderr.strip())
    text = open(svg).read() if os.path.exists(svg) else ""
    for name, _ in step_parts.PARTS:
        check(">%s<" % name in text, "the picture names part '%s'" % name)
    for target, base in (("m4f", 1000), ("m3", 3000)):
        for k in range(len(step_parts.PARTS)):
            check(" %d<" % (base + 37 * k) in text or " %d</" % (base + 37 * k) in text,
                  "%s: the picture shows part %d's figure %d" % (target, k, base + 37 * k))
    check("9493" in text and "2320" in text, "the M3 panel's title gives the issue's totals")

    png = os.path.join(d, "parts.png")
    r = plot("--out", png, files["none"])
    check(r.returncode == 0 and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n",
          "one panel without issue columns: a PNG (%s)" % r.stderr.strip())

    def bad(content, what, out=None):
        p = os.path.join(d, "bad.json")
        with open(p, "w") as f:
            f.write(content)
        r = plot("--out", out or os.path.join(d, "bad.png"), p)
        ok = r.returncode == 2 and "Traceback" not in r.stderr and r.stderr.startswith("plot-step-parts: ")
        check(ok, "%s: exit 2 with a message (got %d: %s)" % (what, r.returncode, r.stderr.strip()[-200:]))

    good = json.load(open(files["m4f"]))
    bad("{", "malformed JSON")
    bad("[]", "not an object")
    bad(json.dumps({"parts": []}), "no parts")
    bad(json.dumps(dict(good, parts=[{"name": "x"}])), "a part without its figure")
    bad(json.dumps(dict(good, parts=[{"name": "x", "now": "many"}])), "a figure that is a word")
    bad(json.dumps(dict(good, parts=[{"name": "x", "now": True}])), "a figure that is a bool")
    bad(json.dumps(dict(good, parts=[{"name": "x", "now": -3}])), "a negative figure")
    bad(json.dumps(dict(good, parts=[{"name": "x", "now": 1, "floor": "~abc"}])), "a bad '~' figure")
    bad(json.dumps(dict(good, total=None)), "no total")
    bad(json.dumps(dict(good, issue_total=[1])), "a short issue total")
    bad(json.dumps(good), "an unwritable picture", out=os.path.join(d, "no", "such", "dir.png"))
    r = plot("--out", png, os.path.join(d, "missing.json"))
    check(r.returncode == 2 and "Traceback" not in r.stderr, "a missing file: exit 2")

    r = subprocess.run(["/usr/bin/python3", os.path.join(tools, "insn-profile.py"), "x.elf", "x.txt",
                        "--json", os.path.join(d, "x.json")], capture_output=True, text=True)
    check(r.returncode == 2 and "--json needs --parts" in r.stderr, "insn-profile.py --json without --parts")

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
