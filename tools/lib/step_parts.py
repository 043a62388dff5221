# SPDX-License-Identifier: Apache-2.0
"""The control step's parts, as issue 10's table splits it, for tools/insn-profile.py --parts.

An executed address is given to a part by its inline chain (arm-none-eabi-addr2line -i): the
innermost frame that one of PARTS' patterns names decides. An address inside an out-of-line
helper that no pattern names (sinCos, the libgcc helpers) is shared out among the parts of its
call sites (the direct BL / B.W to its entry, from the disassembly), in proportion to how often
each call site ran: the assumption is that every call of a helper costs the same, which holds
for the branch-free helpers of the step (sin/cos) and is an estimate otherwise. What no pattern
and no call site reaches is "unattributed".
"""
import bisect
import collections
import re
import subprocess

# The parts, in issue 10's order: (name, patterns of the functions that make it). A pattern is a
# regular expression searched in a demangled function name of the inline chain.
PARTS = [
    ("receive of the completing frame (E2E, decode, assembly)",
     [r"SensorSampleAssembler", r"e2e::check", r"::onFrame\b", r"Replay<.*>::feed"]),
    ("sample acceptance (freshness, supervision)",
     [r"SampleFreshness", r"Supervisor::", r"::sameValues", r"::noteLatency"]),
    ("helix reference (sin/cos)",
     [r"HelixTrajectory", r"MissionTrajectory", r"::referenceAt", r"ReferenceSample"]),
    ("LESO x 5 and the heading unwrap", [r"LesoState", r"Leso<", r"HeadingUnwrapper", r"::estimate\b"]),
    ("NTSM law x 5", [r"NtsmLaw", r"LadrcLaw", r"PidLaw"]),
    ("attitude and B^-1", [r"makeAttitude", r"thrustFromVirtual"]),
    ("update() glue (copies, dispatch, finite checks)", [r"TrackingController<.*>::"]),
    ("allocation, saturation, quantisation",
     [r"ThrusterStage<.*>::allocate", r"ThrusterStage<.*>::quantise", r"allocateForces", r"ThrustCurve"]),
    ("applied-thrust feedback",
     [r"producedInto", r"virtualFromThrust", r"setAppliedThrust"]),
    ("runStep glue (step info, flags)",
     [r"ControlTask<.*>::(runStep|controlStep|actuateStep)"]),
    ("transmit 3 ThrCmd frames (encode, CRC, push)",
     [r"sendCommands", r"ThrusterCommandEncoder", r"e2e::protect", r"protectAs", r"CanBus",
      r"ControlTask<.*>::push\b"]),
]

# Issue 10's table: the step as it was when the issue was filed, and the floor of a minimal
# hand-written step of the same math, per part (None: the issue counted that part elsewhere;
# sample acceptance is within its receive and runStep rows). A string keeps the issue's "~".
ISSUE = {
    "m4f": {"today": [239, None, 185, 141, 1245, 302, 298, 374, 171, 193, 793],
            "floor": [110, None, 97, 128, 524, 140, 0, 216, 167, "~15", 203],
            "total": (3989, 1718)},
    "m3": {"today": [240, None, 369, 871, 3944, 728, 255, "~790", "~570", "~400", 768],
           "floor": [110, None, "~100", "~320", "~930", "~170", 0, 148, 186, "~15", 225],
           "total": (9493, 2320)},
}

def run(cmd, stdin=None):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, input=stdin).stdout


def inline_chains(elf, addrs):
    """address -> [innermost function, ..., outermost function], demangled."""
    out = run(["arm-none-eabi-addr2line", "-e", elf, "-a", "-f", "-C", "-i"],
              "\n".join(hex(a) for a in addrs) + "\n").splitlines()
    chains, cur = {}, None
    i = 0
    while i < len(out):
        line = out[i]
        if re.fullmatch(r"0x[0-9a-f]+", line):
            cur = int(line, 16)
            chains[cur] = []
            i += 1
            continue
        chains[cur].append(line)
        i += 2  # function, then file:line
    return chains


def bare(fn):
    """The function's qualified name without its parameter list (types there name other classes)."""
    fn = fn.replace("(anonymous namespace)", "{anonymous}")
    j = fn.find("operator()")
    if j >= 0:
        return fn[:j + len("operator()")]
    i = fn.find("(")
    return fn[:i] if i >= 0 else fn


def part_of(chain):
    for fn in map(bare, chain):
        for k, (_, pats) in enumerate(PARTS):
            if any(re.search(p, fn) for p in pats):
                return k
    return None


def attribute(elf, syms, counts):
    """counts: address -> instructions executed there; syms: sorted (start, end, name).
    Returns (per_part, why, helpers): per_part maps a part's index (None: unattributed) to its
    instructions; why maps (part, decisive function) to instructions; helpers maps a helper's
    name to (instructions, {part: fraction})."""
    starts = [s[0] for s in syms]

    def symbol_of(addr):
        i = bisect.bisect_right(starts, addr) - 1
        return i if i >= 0 and addr < syms[i][1] else None

    # Direct calls and tail calls: callee entry -> [call site address].
    sites = collections.defaultdict(list)
    branch = re.compile(r"^\s*([0-9a-f]+):\s+(bl|b\.w|b)\s+([0-9a-f]+)\s+<")
    for line in run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", elf]).splitlines():
        m = branch.match(line)
        if m:
            target = int(m.group(3), 16)
            t = symbol_of(target)
            if t is not None and syms[t][0] == target:
                sites[target].append(int(m.group(1), 16))
    call_sites = {s for v in sites.values() for s in v}
    chains = inline_chains(elf, sorted(set(counts) | call_sites))

    direct = collections.Counter()
    helper_cost = collections.Counter()
    why = collections.Counter()
    for addr, c in counts.items():
        chain = chains.get(addr, [])
        k = part_of(chain)
        if k is not None:
            direct[k] += c
            why[(k, next(bare(fn) for fn in chain if part_of([fn]) == k))] += c
        else:
            helper_cost[symbol_of(addr)] += c

    memo = {}

    def share(sym, depth=0):
        """Fractions of a helper's cost per part (key None: unattributed)."""
        if sym in memo:
            return memo[sym]
        memo[sym] = {None: 1.0}  # a cycle, or no call site that ran: unattributed
        if sym is None or depth > 8:
            return memo[sym]
        weights = collections.Counter()
        for site in sites.get(syms[sym][0], []):
            n = counts.get(site, 0)
            if n == 0:
                continue
            k = part_of(chains.get(site, []))
            if k is not None:
                weights[k] += n
            else:
                for kk, frac in share(symbol_of(site), depth + 1).items():
                    weights[kk] += n * frac
        total = sum(weights.values())
        if total > 0:
            memo[sym] = {k: w / total for k, w in weights.items()}
        return memo[sym]

    per_part = collections.Counter(direct)
    helpers = {}
    for sym, c in helper_cost.items():
        fr = share(sym)
        helpers[bare(syms[sym][2]) if sym is not None else "?"] = (c, fr)
        for k, frac in fr.items():
            per_part[k] += c * frac
    return per_part, why, helpers


def figures(per_part, per):
    """Instructions per step (per: the profiled intervals): each part's, in PARTS' order, the
    unattributed ones and the total, unrounded (table() and summary() both show these)."""
    return ([per_part.get(k, 0) / per for k in range(len(PARTS))], per_part.get(None, 0) / per,
            sum(per_part.values()) / per)


def table(per_part, per, target):
    """The markdown table, instructions per step (per: the profiled intervals); with issue 10's
    columns when target is one of ISSUE's keys."""
    issue = ISSUE.get(target)
    nows, unattributed, total = figures(per_part, per)
    lines = ["| part | issue 10: today | issue 10: floor | now |", "|---|---:|---:|---:|"] if issue \
        else ["| part | now |", "|---|---:|"]
    for k, (name, _) in enumerate(PARTS):
        now = nows[k]
        if issue:
            t, fl = issue["today"][k], issue["floor"][k]
            lines.append(f"| {name} | {'-' if t is None else t} | {'-' if fl is None else fl} | {now:.0f} |")
        else:
            lines.append(f"| {name} | {now:.0f} |")
    if issue:
        lines.append(f"| unattributed | - | - | {unattributed:.0f} |")
        lines.append(f"| **total** | **{issue['total'][0]}** | **{issue['total'][1]}** | **{total:.0f}** |")
    else:
        lines.append(f"| unattributed | {unattributed:.0f} |")
        lines.append(f"| **total** | **{total:.0f}** |")
    return lines, unattributed


def summary(per_part, per, target):
    """The table's figures as a dict (tools/insn-profile.py --json, read by
    tools/plot-step-parts.py): {"target", "parts": [{"name", "today", "floor", "now"}],
    "unattributed", "total", "issue_total"}. today and floor are issue 10's columns for target
    (None where the issue has no figure, or for a target it has no columns for); a "~"
    figure is kept as the issue's string."""
    issue = ISSUE.get(target)
    nows, unattributed, total = figures(per_part, per)
    rows = [{"name": name,
             "today": issue["today"][k] if issue else None,
             "floor": issue["floor"][k] if issue else None,
             "now": round(nows[k], 1)} for k, (name, _) in enumerate(PARTS)]
    return {"target": target, "parts": rows, "unattributed": round(unattributed, 1),
            "total": round(total, 1), "issue_total": list(issue["total"]) if issue else None}
