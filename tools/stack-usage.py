#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Worst-case stack depth of a call tree in a Cortex-M firmware image (static analysis).

    tools/stack-usage.py IMAGE.elf --root REGEX [--root REGEX ...] [--ci-dir DIR] [--json]

For every function of the image (arm-none-eabi-objdump -d) the frame is the sum of every static
stack-pointer decrement in its body: push/stmdb sp!, vpush, str ... [sp, #-n]!, sub sp, #n.
Summing all of them (not only the prologue's) is an upper bound when a function adjusts sp on
several exclusive paths. Calls are bl/blx to a symbol and tail calls (b/b.w to the start of
another function); an indirect call (blx rN) may reach any function whose address is stored in
a vtable (_ZTV* symbols, read from the image). That is an upper bound, not an exact target set:
the only function pointers on the control path are virtual calls (hal::ICanBus, the clock, the
trajectory), and a call through one interface is charged with the deepest virtual function of
any (the in-memory bus's push with a mission trajectory's sampleStep). A virtual call back into a
function already on the path is not followed (no interface of ours recurses). The depth of a function is its
frame plus the deepest of its callees; a recursive cycle or a dynamic sp adjustment (sub sp, rN)
makes the result unbounded and is reported.

Library code (newlib, libgcc) is covered the same way, which the compiler's own -fstack-usage
files cannot do. Where GCC's -fcallgraph-info=su files (.ci) are found under --ci-dir, each
function's frame from the disassembly is cross-checked against the compiler's static size, and
differences are reported. With link-time optimisation the files are the link's partitions,
IMAGE.ltransN.ltrans.ci beside the image: only the given image's are read, so a folder that holds
two images' files gives each its own (without, every .ci file under DIR).

--root names the functions to analyse by a regular expression on the demangled name (each match
is reported). --via REGEX restricts each root's figure to the paths that pass through a function
matching it (the deepest such path, to the end of that function's own tree): "the control step
below onFrame" is --root onFrame --via controlStep, which no root of its own can give when the
caller inlines the code between them. --avoid REGEX leaves out every path through a matching
function (the step's sending, not the zero sets of a failsafe that share it: --avoid sendZero).
A root from which no path reaches --via is reported as such. Exit status: 0, 1 if a root is unbounded, matches nothing or cannot reach --via, 2 on
usage errors.
"""
import argparse
import json
import os
import re
import subprocess
import sys

OBJDUMP = os.environ.get("OBJDUMP", "arm-none-eabi-objdump")
NM = os.environ.get("NM", "arm-none-eabi-nm")
CXXFILT = os.environ.get("CXXFILT", "arm-none-eabi-c++filt")

FUNC_RE = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSN_RE = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")
TARGET_RE = re.compile(r"^([0-9a-f]+) <([^>+]+)(\+0x[0-9a-f]+)?>")


def reg_count(reglist):
    n = 0
    for part in reglist.split(","):
        part = part.strip()
        m = re.match(r"([rsd])(\d+)-[rsd](\d+)", part)
        if m:
            n += int(m.group(3)) - int(m.group(2)) + 1
        elif part:
            n += 1
    return n


def parse_disassembly(image):
    out = subprocess.run([OBJDUMP, "-d", "--no-show-raw-insn", image], check=True,
                         capture_output=True, text=True).stdout
    funcs = {}
    cur = None
    for line in out.splitlines():
        m = FUNC_RE.match(line)
        if m:
            cur = {"addr": int(m.group(1), 16), "frame": 0, "calls": set(), "tail": set(),
                   "indirect": False, "dynamic": False}
            funcs[m.group(2)] = cur
            continue
        m = INSN_RE.match(line)
        if not m or cur is None:
            continue
        op, args = m.group(2), m.group(3).split(";")[0].strip()
        base = op.split(".")[0]
        if base in ("push", "vpush") or (base == "stmdb" and args.startswith("sp!")):
            regs = args[args.find("{") + 1:args.find("}")]
            size = 8 if re.search(r"\bd\d+", regs) else 4
            cur["frame"] += size * reg_count(regs)
        elif base in ("str", "vstr", "strd") and re.search(r"\[sp, #-(\d+)\]!", args):
            cur["frame"] += int(re.search(r"\[sp, #-(\d+)\]!", args).group(1))
        elif base in ("sub", "subw") and re.match(r"sp, (sp, )?#\d+", args):
            cur["frame"] += int(re.search(r"#(\d+)", args).group(1))
        elif base in ("sub", "subw") and re.match(r"sp, (sp, )?r\d+", args):
            cur["dynamic"] = True
        elif base in ("bl", "blx"):
            t = TARGET_RE.match(args)
            if t:
                cur["calls"].add(t.group(2))
            elif re.match(r"r\d+|ip|lr", args):
                cur["indirect"] = True
        elif base == "b" or (base == "bx" and args != "lr"):
            t = TARGET_RE.match(args)
            if t and t.group(3) is None:
                cur["tail"].add(t.group(2))
            elif base == "bx":
                cur["indirect"] = True
    for name, f in funcs.items():
        f["tail"].discard(name)
    return funcs


def vtable_targets(image, funcs):
    """Functions whose address (Thumb bit set) appears in a _ZTV* object of the image."""
    syms = subprocess.run([NM, "-S", "--defined-only", image], check=True, capture_output=True,
                          text=True).stdout
    by_addr = {f["addr"]: name for name, f in funcs.items()}
    targets = set()
    for line in syms.splitlines():
        w = line.split()
        if len(w) != 4 or not w[3].startswith("_ZTV"):
            continue
        start, size = int(w[0], 16), int(w[1], 16)
        dump = subprocess.run([OBJDUMP, "-s", "--start-address=%d" % start,
                               "--stop-address=%d" % (start + size), image], check=True,
                              capture_output=True, text=True).stdout
        data = bytearray()
        for dl in dump.splitlines():
            m = re.match(r"^\s*[0-9a-f]+ ((?:[0-9a-f]{2,8} ){1,4})", dl + " ")
            if m:
                for word in m.group(1).split():
                    data += bytes.fromhex(word)
        for i in range(0, len(data) - 3, 4):
            v = int.from_bytes(data[i:i + 4], "little") & ~1
            if v in by_addr:
                targets.add(by_addr[v])
    return targets


def demangle(names):
    out = subprocess.run([CXXFILT], input="\n".join(names), capture_output=True, text=True,
                         check=True).stdout.splitlines()
    return dict(zip(names, out))


def ci_files(ci_dir, image):
    """The .ci files under ci_dir that describe image: the link-time partitions named after it
    (IMAGE.ltransN.ltrans.ci, a build with link-time optimisation) where there are any, so that
    two images in one folder are not mixed; otherwise every .ci file (per object, without)."""
    found = []
    for root, _, files in os.walk(ci_dir):
        found += [os.path.join(root, fn) for fn in files if fn.endswith(".ci")]
    prefix = os.path.basename(image) + ".ltrans"
    own = [p for p in found if os.path.basename(p).startswith(prefix)]
    return sorted(own or found)


def read_ci(ci_dir, image):
    """{mangled name: static frame bytes} from image's .ci files under ci_dir (ci_files())."""
    sizes = {}
    node = re.compile(r'node: \{ title: "([^"]+)" label: "[^"]*\\n(\d+) bytes \((\w+)[^"]*"')
    for path in ci_files(ci_dir, image):
        with open(path, errors="replace") as f:
            for m in node.finditer(f.read()):
                # Functions defined in the unit are titled "file:mangled".
                sizes[m.group(1).rsplit(":", 1)[-1]] = (int(m.group(2)), m.group(3))
    return sizes


AVOID = set()  # functions no path enters (--avoid)


def callees_of(f, indirect, state):
    """The functions f may call: its direct and tail calls, and for an indirect call every vtable
    target that is not already on the path (state: name -> "active" while on it); none of AVOID."""
    callees = set(f["calls"]) | set(f["tail"])
    if f["indirect"]:
        # A virtual call back into a function already on the path is not followed: none of
        # our interfaces calls itself through a vtable (the direct edges still are).
        callees |= {t for t in indirect if state.get(t) != "active"}
    return callees - AVOID


def with_frame(name, f, best, path):
    """(bytes, path) of function f (named name) above its deepest callee path (best bytes or
    None if unbounded): None as well when f moves sp by a run-time amount."""
    if best is None or f["dynamic"]:
        return (None, [name + (" (dynamic sp)" if f["dynamic"] else "")] + path)
    return (f["frame"] + best, [name] + path)


def analyse(funcs, indirect):
    memo, state = {}, {}

    def depth(name):
        if name in memo:
            return memo[name]
        if state.get(name) == "active":
            return (None, [name + " (recursion)"])
        f = funcs.get(name)
        if f is None:
            return (0, [name + " (not in image)"])
        state[name] = "active"
        best, path = 0, []
        callees = callees_of(f, indirect, state)
        for c in sorted(callees):
            d, p = depth(c)
            if d is None:
                best, path = None, p
                break
            if d > best:
                best, path = d, p
        state[name] = "done"
        memo[name] = with_frame(name, f, best, path)
        return memo[name]

    return depth


UNREACHED = "unreached"


def analyse_via(funcs, indirect, depth, via):
    """depth_via(name): (bytes, path) of the deepest path from name through a function of the
    set via, (None, path) if such a path is unbounded, (UNREACHED, []) if none reaches via."""
    memo, state = {}, {}

    def depth_via(name):
        if name in via:
            return depth(name)
        if name in memo:
            return memo[name]
        f = funcs.get(name)
        if f is None or state.get(name) == "active":
            # A cycle that reaches via is already unbounded in depth(); not followed twice here.
            return (UNREACHED, [])
        state[name] = "active"
        best, path = UNREACHED, []
        for c in sorted(callees_of(f, indirect, state)):
            d, p = depth_via(c)
            if d is None:
                best, path = None, p
                break
            if d != UNREACHED and (best == UNREACHED or d > best):
                best, path = d, p
        state[name] = "done"
        memo[name] = (UNREACHED, []) if best == UNREACHED else with_frame(name, f, best, path)
        return memo[name]

    return depth_via


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("image", help="the firmware image (ELF)")
    ap.add_argument("--root", action="append", required=True, metavar="REGEX",
                    help="functions to analyse, by a regular expression on the demangled name (repeatable)")
    ap.add_argument("--via", metavar="REGEX",
                    help="only the paths through a function matching this (demangled name)")
    ap.add_argument("--avoid", metavar="REGEX",
                    help="leave out the paths through a function matching this (demangled name)")
    ap.add_argument("--ci-dir", metavar="DIR", help="folder searched for GCC's .ci files, to cross-check frames")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    a = ap.parse_args()
    if not os.path.isfile(a.image):
        print("stack-usage.py: no such image %s" % a.image, file=sys.stderr)
        return 2
    funcs = parse_disassembly(a.image)
    indirect = vtable_targets(a.image, funcs)
    names = sorted(funcs)
    dem = demangle(names)
    if a.avoid:
        arx = re.compile(a.avoid)
        AVOID.update(n for n in names if arx.search(dem[n]))
    depth = analyse(funcs, indirect)
    via = None
    if a.via:
        vrx = re.compile(a.via)
        via = {n for n in names if vrx.search(dem[n])}
        if not via:
            print("stack-usage.py: no function matches --via %r" % a.via, file=sys.stderr)
            return 1
        depth = analyse_via(funcs, indirect, depth, via)
    results, status = [], 0
    for pattern in a.root:
        rx = re.compile(pattern)
        matched = [n for n in names if rx.search(dem[n])]
        if not matched:
            print("stack-usage.py: no function matches %r" % pattern, file=sys.stderr)
            status = 1
        for n in matched:
            d, path = depth(n)
            if d == UNREACHED:
                print("stack-usage.py: no path from %s reaches --via %r" % (dem[n], a.via), file=sys.stderr)
                status = 1
                continue
            if d is None:
                status = 1
            results.append({"root": dem[n], "bytes": d, "via": a.via,
                            "path": [dict(name=dem.get(p, p), frame=funcs[p]["frame"])
                                     if p in funcs else dict(name=p, frame=None) for p in path]})
    check = None
    if a.ci_dir:
        ci = read_ci(a.ci_dir, a.image)
        compared, diffs = 0, []
        for n, f in funcs.items():
            if n in ci:
                compared += 1
                if ci[n][0] != f["frame"]:
                    diffs.append({"name": dem[n], "objdump": f["frame"], "gcc": ci[n][0]})
        check = {"compared": compared, "differences": diffs}
    if a.json:
        print(json.dumps({"image": a.image, "roots": results, "ci_check": check,
                          "indirect_targets": sorted(dem.get(t, t) for t in indirect)}, indent=1))
        return status
    for r in results:
        print("%s: %s bytes" % (r["root"], "UNBOUNDED" if r["bytes"] is None else r["bytes"]))
        for p in r["path"]:
            print("    %6s  %s" % ("?" if p["frame"] is None else p["frame"], p["name"]))
    if check is not None:
        print("cross-check against GCC .ci: %d functions compared, %d differ"
              % (check["compared"], len(check["differences"])))
        for d in check["differences"]:
            print("    objdump %d, gcc %d: %s" % (d["objdump"], d["gcc"], d["name"]))
    return status


if __name__ == "__main__":
    sys.exit(main())
