#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Compares a self-test image's console output with the host reference's.

    compare_selftest.py TARGET_OUT HOST_OUT [--float]

Both are auv-selftest outputs (firmware/selftest/selftest_main.cpp), both passes ("s" and "v"
step lines, "digest:" and "digest-vehicle:") and the encoder's clamp ("c" lines). "info:" lines
and the board name are not compared. Exit 0 if every step line, every "c" line and the digests
are identical (bit-identical commands and tau); otherwise prints how many steps differ, the largest command
difference in LSB and, with --float, the largest relative difference of tau (decoded from the
bit patterns), and exits 1.
"""
import struct
import sys


# The passes' line tags and digest names (selftest_main.cpp): the paper's controller ("s"), the
# PID baseline on the real vehicle's thrusters ("v") and the encoder's clamp ("c", commands only).
PASSES = ("s", "v", "c")
DIGESTS = ("digest:", "digest-vehicle:")


def load(path):
    steps, digest, header = {}, None, None
    with open(path, errors="replace") as f:
        for line in f:
            w = line.split()
            if not w or w[0] == "info:":
                continue
            if w[0] in PASSES:
                steps[(w[0], int(w[1]))] = w[2:]
            elif w[0] in DIGESTS:
                digest = (digest or {})
                digest[w[0]] = " ".join(w[1:])
            elif line.startswith("auv-selftest: scalar="):
                header = [x for x in w[1:] if not x.startswith("board=")]
    return steps, digest, header


def s16(h):
    v = int(h, 16)
    return v - 65536 if v >= 32768 else v


def f32(h):
    return struct.unpack("<f", struct.pack("<I", int(h, 16)))[0]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        sys.exit(__doc__)
    ts, td, th = load(args[0])
    hs, hd, hh = load(args[1])
    if not ts or th != hh or sorted(ts) != sorted(hs):
        print("compare_selftest: FAIL: different runs (target %s, %d steps; host %s, %d steps)"
              % (th, len(ts), hh, len(hs)))
        return 1
    differ, max_cmd, max_rel, worst = 0, 0, 0.0, None
    for k in sorted(ts):
        a, b = ts[k], hs[k]
        if a == b:
            continue
        differ += 1
        cmd = max(abs(s16(x) - s16(y)) for x, y in zip(a[:6], b[:6]))
        max_cmd = max(max_cmd, cmd)
        if "--float" in sys.argv:
            for x, y in zip(a[6:11], b[6:11]):
                fx, fy = f32(x), f32(y)
                rel = abs(fx - fy) / max(abs(fy), 1e-30)
                if rel > max_rel:
                    max_rel, worst = rel, k
    if differ == 0 and td == hd:
        print("compare_selftest: bit-identical, %d steps, %s"
              % (len(ts), "; ".join("%s %s" % kv for kv in sorted(td.items()))))
        return 0
    print("compare_selftest: FAIL: %d of %d steps differ; largest command difference %d LSB"
          % (differ, len(ts), max_cmd))
    if "--float" in sys.argv:
        print("compare_selftest: largest relative tau difference %.3g (step %s)" % (max_rel, worst))
    print("compare_selftest: target %s\ncompare_selftest: host   %s" % (td, hd))
    return 1


if __name__ == "__main__":
    sys.exit(main())
