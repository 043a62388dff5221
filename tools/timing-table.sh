#!/usr/bin/env bash
# Builds what is needed and prints the timing, stack and memory figures of the control step as
# one markdown table:
#   tools/timing-table.sh [--no-build] [--no-host] [--plot PICTURE]
#
# Builds the m4f and m3 presets (build/m4f, build/m3) and the host preset's auv-bench
# (build/host), then
#   - runs every benchmark image (firmware/bench) under QEMU with the instruction-counting TCG
#     plugin: instructions per step, min/max over the recorded case and over every branch input;
#     the WCET bound is the max over all step cases (see firmware/bench/bench_main.cpp);
#   - with the same run, the plugin's cycle estimate (run-qemu.sh --cycles: each instruction
#     weighted by the Cortex-M4 / Cortex-M3 TRM cycle table, zero-wait-state memory; docs/cycles.md)
#     and its µs at 168 MHz (M4F) / 72 MHz (M3), of the recorded case's mean and of the WCET bound,
#     for m4f-float and m3-q16.16;
#   - tools/stack-usage.py on each image: worst-case stack of ControlTask::onFrame (any frame:
#     a navigation frame that runs the step, or a MisData frame completing a mission), of the
#     control step (onFrame's paths through its three parts, ControlTask::controlStep,
#     actuateStep and sendCommands: the frame that completes a sample, and an accepted Arm that
#     runs the newest sample's step), of ControlTask::onTick and of TrackingController::update;
#   - arm-none-eabi-size of each self-test and benchmark image (flash = text + data,
#     RAM = data + bss, including the 16 KiB main stack reserve);
#   - sizeof(TrackingController<T>), sizeof(ControlTask<T>) and sizeof(TaskStore<T>) as the
#     images print them;
#   - the recorded case part by part beside issue 10's "today" and "floor" columns, for
#     m4f-float and m3-q16.16 (a profiling run each; tools/insn-profile.py --parts);
#   - build/host/sim_host/auv-bench: host wall-clock ns per step (its own tables, appended).
# Instruction counts are deterministic (QEMU TCG plugin, no wall clock); host ns are wall clock.
# --no-build uses the images as they are; --no-host skips auv-bench; --plot PICTURE also draws
# the two part-by-part tables (tools/plot-step-parts.py; docs/figures/step_parts.png is this).
# SPDX-License-Identifier: Apache-2.0
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=1 host=1 plot=
usage() { awk 'NR > 1 && /^#/ { if (!/SPDX-License-Identifier/) { sub(/^# ?/, ""); print } next } NR > 1 { exit }' "$0"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --no-build) build=0 ;;
    --no-host) host=0 ;;
    --plot)
      [[ $# -ge 2 && -n $2 ]] || { echo "timing-table.sh: --plot needs a file name" >&2; exit 2; }
      plot=$(realpath -m -- "$2"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "timing-table.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
  shift
done
cd "$root"
if [[ $build -eq 1 ]]; then
  for p in m4f m3; do
    cmake --preset "$p" >/dev/null
    cmake --build --preset "$p" >/dev/null
  done
  if [[ $host -eq 1 ]]; then
    [[ -f build/host/CMakeCache.txt ]] || cmake --preset host >/dev/null
    cmake --build --preset host --target auv-bench >/dev/null
  fi
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# image board variant-label
images=(
  "build/m4f/firmware/bench/auv-bench.elf an386 m4f-float"
  "build/m4f/firmware/bench/auv-bench-libm.elf an386 m4f-float-newlib"
  "build/m3/firmware/bench/auv-bench.elf an385 m3-q16.16"
  "build/m3/firmware/bench/auv-bench-float.elf an385 m3-float"
  "build/m3/firmware/bench/auv-bench-float-libm.elf an385 m3-float-newlib"
)
for entry in "${images[@]}"; do
  read -r img board label <<<"$entry"
  core=m4; [[ $board == an385 ]] && core=m3
  tools/run-qemu.sh --board "$board" "$img" --timeout 120 --cycles "$core" --insn-out "$work/$label.insn" \
    >"$work/$label.out" 2>/dev/null
  python3 tests/target/bench_report.py "$work/$label.out" "$work/$label.insn" --core "$core" --check --json \
    >"$work/$label.bench.json"
  python3 tools/stack-usage.py "$img" --json \
    --root 'Replay<.*>::feed' --root 'TrackingController<.*>::(update|step|stepInto|stepBody|stepFlattened)\(' \
    --root 'ControlTask<.*>::onTick' >"$work/$label.stack.json"
  # The step's three out-of-line parts; the zero sets of a failsafe or a disarm also send
  # through sendCommands, and are not the step.
  python3 tools/stack-usage.py "$img" --json --root 'Replay<.*>::feed' \
    --via 'ControlTask<.*>::(controlStep|actuateStep|sendCommands)' \
    --avoid 'ControlTask<.*>::sendZero' >"$work/$label.stack-step.json"
  arm-none-eabi-size -B "$img" | awk 'NR==2{print $1, $2, $3}' >"$work/$label.size"
done
for p in m4f m3; do
  arm-none-eabi-size -B "build/$p/firmware/selftest/auv-selftest.elf" | awk 'NR==2{print $1, $2, $3}' \
    >"$work/selftest-$p.size"
done

python3 - "$work" <<'EOF'
import json, sys, os
work = sys.argv[1]
labels = ["m4f-float", "m4f-float-newlib", "m3-q16.16", "m3-float", "m3-float-newlib"]
goal_insn = {"m4f-float": "<= 1500 mean, 1600 bound", "m3-q16.16": "<= 2500 bound"}
rows = []
def add(fig, var, val, goal="", kind=""):
    rows.append((fig, var, val, goal, kind))
def case(b, name):
    return next((c for c in b["cases"] if c["case"] == name), None)
for l in labels:
    b = json.load(open(os.path.join(work, l + ".bench.json")))
    seq, tc = case(b, "step.sequence"), case(b, "tc.update")
    steps = [c for c in b["cases"] if c["case"].startswith("step.")]
    add("control step (frame in -> ThrCmd frames out), instructions min / max, recorded case",
        l, "%d / %d" % (seq["min"], seq["max"]), goal_insn.get(l, ""), "insn (QEMU TCG plugin)")
    add("control step, WCET bound (max over recorded case + branch inputs), instructions", l,
        "%d (%s)" % (b["wcet"]["insns"], b["wcet"]["case"]), goal_insn.get(l, ""), "insn (QEMU TCG plugin)")
    if l in ("m4f-float", "m3-q16.16"):
        kind = "cycles (estimate, zero-wait-state, TRM tables)"
        mhz = b["cycles"]["clock_mhz"]
        add("control step, cycles: recorded-case mean / WCET bound (max over every step case)", l,
            "%.0f / %d (%s)" % (seq["cycles_mean"], b["wcet"]["cycles"], b["wcet"]["cycles_case"]), "", kind)
        add("control step, µs at %.0f MHz: recorded-case mean / WCET bound" % mhz, l,
            "%.1f / %.1f" % (seq["us_mean"], b["wcet"]["us"]), "", kind)
    add("TrackingController::update, instructions min / max", l,
        "%d / %d" % (tc["min"], tc["max"]), "", "insn (QEMU TCG plugin)")
    parts = ["part.reference", "part.observer", "part.law", "part.decoupling", "part.allocation"]
    add("  parts, max: reference / observer+unwrap / NTSM law x5 / decoupling / allocation", l,
        " / ".join(str(case(b, p)["max"]) for p in parts), "", "insn (QEMU TCG plugin)")
for base, alt in (("m4f-float", "m4f-float-newlib"), ("m3-float", "m3-float-newlib")):
    a = case(json.load(open(os.path.join(work, base + ".bench.json"))), "tc.update")
    n = case(json.load(open(os.path.join(work, alt + ".bench.json"))), "tc.update")
    add("TrackingController::update mean, newlib / own math", base.split("-")[0],
        "%.0f / %.0f = %.2fx" % (n["mean"], a["mean"], n["mean"] / a["mean"]), "", "insn ratio")
for l in labels:
    s = json.load(open(os.path.join(work, l + ".stack.json")))
    r = {}
    for x in s["roots"]:  # update() is a forwarder to step() where GCC keeps step() out of line
        k = next((n for n in ("feed", "onTick") if n in x["root"]), "update")
        r[k] = max(r.get(k) or 0, x["bytes"] or 0)
    r["step"] = max((x["bytes"] or 0) for x in json.load(open(os.path.join(work, "%s.stack-step.json" % l)))["roots"])
    add("worst-case stack, the control step (onFrame of a completing frame or an accepted Arm, through "
        "controlStep, actuateStep, sendCommands), bytes", l, "%s" % r.get("step"), "<= 512",
        "static (objdump call graph)")
    add("  worst-case stack, onFrame any frame / onTick / TrackingController::update, bytes",
        l, "%s / %s / %s" % (r.get("feed"), r.get("onTick"), r.get("update")), "",
        "static (objdump call graph)")
for l in labels:
    t, d, bss = map(int, open(os.path.join(work, l + ".size")).read().split())
    add("bench image flash / RAM (incl. 16 KiB stack), bytes", l, "%d / %d" % (t + d, d + bss), "", "arm-none-eabi-size")
for p in ("m4f", "m3"):
    t, d, bss = map(int, open(os.path.join(work, "selftest-%s.size" % p)).read().split())
    add("self-test image flash / RAM (incl. 16 KiB stack), bytes", p + (" float" if p == "m4f" else " q16.16"),
        "%d / %d" % (t + d, d + bss), "", "arm-none-eabi-size")
for l in ("m4f-float", "m3-q16.16"):
    info = json.load(open(os.path.join(work, l + ".bench.json")))["info"]
    add("controller state sizeof(TrackingController) / sizeof(ControlTask), bytes", l,
        "%d / %d" % (info["sizeof_TrackingController"], info["sizeof_ControlTask"]), "<= 1024", "sizeof on target")
    add("the task's cold storage sizeof(TaskStore), bytes", l, "%d" % info["sizeof_TaskStore"], "",
        "sizeof on target")
print("| figure | target / variant | value | goal | kind |")
print("|---|---|---|---|---|")
for r in rows:
    print("| %s | %s | %s | %s | %s |" % r)
EOF

for entry in "build/m4f/firmware/bench/auv-bench.elf an386 m4f m4f-float M4F float" \
             "build/m3/firmware/bench/auv-bench.elf an385 m3 m3-q16.16 M3 Q16.16"; do
  read -r img board target label title <<<"$entry"
  # The recorded case's intervals, as the bench's own console states them.
  range=$(python3 tests/target/bench_report.py --range step.sequence "$work/$label.out")
  tools/run-qemu.sh --board "$board" "$img" --timeout 120 --insn-count --insn-profile "$work/$target.profile" \
    --profile-intervals "$range" >/dev/null 2>&1
  echo
  echo "The recorded case part by part, $title, instructions per step (tools/insn-profile.py --parts):"
  echo
  tools/insn-profile.py "$img" "$work/$target.profile" --per "${range#*:}" --parts "$target" \
    --json "$work/$target.parts.json"
done
if [[ -n $plot ]]; then
  echo
  tools/plot-step-parts.py --out "$plot" "$work/m4f.parts.json" "$work/m3.parts.json"
fi

if [[ $host -eq 1 ]]; then
  echo
  echo "Host (wall clock, build/host/sim_host/auv-bench):"
  echo
  build/host/sim_host/auv-bench 2>/dev/null
fi
