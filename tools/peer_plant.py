#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""A peer that no part of our code writes: plays the navigation side of the bus from the DBC
(python3-can on SocketCAN, python3-canmatrix for the DBC, the E2E header implemented here from
the DBC's description) against auv-ctl, and checks the controller's answers.

  /usr/bin/python3 tools/peer_plant.py --ctl build/.../auv-ctl --dbc firmware/protocol/auv.dbc \
      --scenario tests/hil/peer-north.scn --mission tests/hil/peer-north-mission.txt \
      [--iface vcan0] [--samples 40]

The scenario's reference stands 5 m north of the origin; the peer holds the vehicle at the
origin (level, heading north) and sends that constant sample stream in lockstep (sample k, wait
for the thruster commands answering k). Checks:
  - every ThrCmd frame: 8 bytes, E2E CRC valid, alive counter +1 per frame of that message,
    SampleIndex = the sample sent, each thrust within the DBC's [-1, 1) range;
  - the direction: surge pair (Thr0, Thr1) positive and equal, sway, heave pairs zero;
  - a sample whose NavPosX frame has a wrong CRC is not answered, the next complete one is,
    and CtrlErrors then counts the CRC error; CtrlStatus reports Running;
  - it is also the supervisor (docs/supervision.md, docs/missions.md): with sample 0 it uploads
    the mission (the scenario's reference as an auv-supervise mission file; its MisData frames
    from `auv-supervise --print-mission`, built from the DBC), starts it and sends SupCmd Arm,
    then a heartbeat every 100 ms of lockstep time; CtrlArm answers the Arm as accepted and
    reports Armed;
  - a SupCmd Disarm is answered by a zero thruster set at once and CtrlArm Disarmed;
  - auv-ctl stops cleanly (exit 0) on SIGTERM.
Exit 0 pass, 1 fail, 77 skip (no python-can/canmatrix, or no CAN interface), 2 usage.
"""
import argparse
import logging
import os
import signal
import subprocess
import sys
import time

from e2e_ref import e2e_crc

# canmatrix logs a warning for every optional format whose module is missing (ldf, xls,
# ...) while it is imported; this tool reads only DBC, so those lines are noise.
_CANMATRIX_LOG = logging.getLogger("canmatrix.formats")
_CANMATRIX_LOG.setLevel(logging.ERROR)
try:
    import can
    import canmatrix.formats
except ImportError as exc:  # pragma: no cover - depends on the machine
    print(f"SKIP: python-can or canmatrix not importable by {sys.executable} ({exc}); install "
          "Debian's python3-can and python3-canmatrix and run with /usr/bin/python3")
    sys.exit(77)
_CANMATRIX_LOG.setLevel(logging.NOTSET)  # its load errors are real

NAV = ("NavPosX", "NavPosY", "NavDepth", "NavAtt")
THR = ("ThrCmd01", "ThrCmd23", "ThrCmd45")  # six thrusters: three frames
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)
    return ok


class Dbc:
    def __init__(self, path):
        db = next(iter(canmatrix.formats.loadp(path).values()))
        self.db = db
        self.by_name = {f.name: f for f in db.frames}
        self.by_id = {f.arbitration_id.id: f for f in db.frames}

    def data_id(self, frame):
        return int(frame.attribute("E2EDataID", self.db))

    def encode(self, name, values, counter):
        fr = self.by_name[name]
        sig = dict(values, AliveCounter=counter, Crc=0)
        data = bytearray(fr.encode(sig))
        data[0] = e2e_crc(self.data_id(fr), data)
        return can.Message(arbitration_id=fr.arbitration_id.id, is_extended_id=False, data=data)

    def decode(self, msg):
        fr = self.by_id[msg.arbitration_id]
        return fr, {k: v.phys_value for k, v in fr.decode(bytearray(msg.data)).items()}


def wait_socket(pid, timeout_s=10.0):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        try:
            if any(os.readlink(f"/proc/{pid}/fd/{fd}").startswith("socket:")
                   for fd in os.listdir(f"/proc/{pid}/fd")):
                return True
        except OSError:
            return False
        time.sleep(0.05)
    return False


class Peer:
    def __init__(self, dbc, bus):
        self.dbc, self.bus = dbc, bus
        self.nav_counter = {n: 0 for n in NAV}
        self.sup_counter = 0
        self.arm = []
        self.thr_counter = {}
        self.status, self.errors = [], []
        self.frame_problems = 0
        self.mission = []  # (id, data) of the MisData transfer and start, sent with sample 0

    def send_sample(self, k, corrupt=None):
        values = {"NavPosX": {"X": 0.0, "SampleIndex": k}, "NavPosY": {"Y": 0.0, "SampleIndex": k},
                  "NavDepth": {"Z": 0.0, "SampleIndex": k},
                  "NavAtt": {"Theta": 0.0, "Psi": 0.0, "SampleIndex": k}}
        for name in NAV:
            msg = self.dbc.encode(name, values[name], self.nav_counter[name])
            self.nav_counter[name] = (self.nav_counter[name] + 1) % 15
            if name == corrupt:
                msg.data[0] ^= 0x5A
            self.bus.send(msg)
        if k == 0:  # the mission and its start before the Arm, as auv-plant sends them
            for can_id, data in self.mission:
                self.bus.send(can.Message(arbitration_id=can_id, data=data, is_extended_id=False))
        if k % 2 == 0:  # the supervisor's 100 ms at 20 Hz, after the sample (the Arm finds it fresh)
            cmd = {"Command": 1 if k == 0 else 0, "CommandSeq": 1}
            self.bus.send(self.dbc.encode("SupCmd", cmd, self.sup_counter))
            self.sup_counter = (self.sup_counter + 1) % 15

    def command(self, command, seq):
        """One SupCmd frame (Command from the DBC's value table) under sequence seq."""
        self.bus.send(self.dbc.encode("SupCmd", {"Command": command, "CommandSeq": seq}, self.sup_counter))
        self.sup_counter = (self.sup_counter + 1) % 15

    def receive(self, k, timeout_s):
        """ThrCmd values answering sample k (None: any sample), or None if none came within timeout_s."""
        got, end = {}, time.monotonic() + timeout_s
        while len(got) < len(THR):
            left = end - time.monotonic()
            if left <= 0:
                return None
            msg = self.bus.recv(timeout=left)
            if msg is None:
                return None
            fr, sig = self.dbc.decode(msg)
            if not self.valid(fr, msg):
                continue
            if fr.name == "CtrlStatus":
                self.status.append(sig)
            elif fr.name == "CtrlErrors":
                self.errors.append(sig)
            elif fr.name == "CtrlArm":
                self.arm.append(sig)
            elif fr.name in THR:
                if k is not None and int(sig["SampleIndex"]) != k:
                    self.frame_problems += 1
                    check(False, f"{fr.name} answers sample {int(sig['SampleIndex'])}, expected {k}")
                    continue
                got[fr.name] = sig
        return got

    def valid(self, fr, msg):
        ok = len(msg.data) == 8 and not msg.is_extended_id
        ok = ok and e2e_crc(self.dbc.data_id(fr), msg.data) == msg.data[0]
        counter = msg.data[1] & 0x0F
        last = self.thr_counter.get(fr.name)
        ok = ok and counter <= 14 and (last is None or counter == (last + 1) % 15)
        self.thr_counter[fr.name] = counter
        if not ok:
            self.frame_problems += 1
            check(False, f"{fr.name}: E2E header invalid ({bytes(msg.data).hex()}, last counter {last})")
        return ok


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ctl", required=True, help="path of the auv-ctl program to test")
    p.add_argument("--dbc", required=True, help="the CAN database, firmware/protocol/auv.dbc")
    p.add_argument("--scenario", required=True, help="scenario file auv-ctl is started with")
    p.add_argument("--iface", default=os.environ.get("AUV_VM_IFACE", "vcan0"),
                   help="CAN interface (default: $AUV_VM_IFACE, else vcan0)")
    p.add_argument("--mission", required=True,
                   help="auv-supervise mission file: the scenario's reference, uploaded before the Arm")
    p.add_argument("--samples", type=int, default=40, help="navigation samples to send (default 40)")
    args = p.parse_args()
    supervise = os.path.join(os.path.dirname(os.path.abspath(__file__)), "auv-supervise")
    printed = subprocess.run([sys.executable, supervise, "--print-mission", args.mission, "--dbc", args.dbc],
                             capture_output=True, text=True)
    if printed.returncode != 0:
        print(f"peer_plant: error: {args.mission}: {printed.stderr.strip()}", file=sys.stderr)
        return 2
    mission = [(int(i, 16), bytes.fromhex(d)) for i, d in (ln.split() for ln in printed.stdout.splitlines())]
    dbc = Dbc(args.dbc)
    # The DBC states commands in % of the limit; here they are fractions of it.
    lsb = dbc.by_name["ThrCmd01"].signal_by_name("Thr0").factor / 100

    try:
        bus = can.Bus(interface="socketcan", channel=args.iface,
                      can_filters=[{"can_id": 0x120, "can_mask": 0x7FC, "extended": False},
                                   {"can_id": 0x180, "can_mask": 0x7FE, "extended": False},
                                   {"can_id": 0x182, "can_mask": 0x7FF, "extended": False}])
    except (OSError, can.CanError) as exc:
        print(f"SKIP: cannot open {args.iface}: {exc}")
        return 77
    ctl = subprocess.Popen([args.ctl, "--can", args.iface, "--mode", "lockstep", "--scenario",
                            args.scenario, "--idle-timeout", "30"])
    try:
        check(wait_socket(ctl.pid), f"auv-ctl (pid {ctl.pid}) opened its socket")
        time.sleep(0.2)  # its filters are set right after the socket is bound
        peer = Peer(dbc, bus)
        peer.mission = mission
        first = None
        answered = 0
        for k in range(args.samples):
            peer.send_sample(k)
            got = peer.receive(k, timeout_s=5.0)
            if got is None:
                check(False, f"sample {k}: no complete set of thruster commands within 5 s")
                break
            answered += 1
            thr = [got["ThrCmd01"]["Thr0"], got["ThrCmd01"]["Thr1"], got["ThrCmd23"]["Thr2"],
                   got["ThrCmd23"]["Thr3"], got["ThrCmd45"]["Thr4"], got["ThrCmd45"]["Thr5"]]
            thr = [float(v) / 100 for v in thr]
            if first is None:
                first = thr
            in_range = all(-1.0 <= v < 1.0 for v in thr)
            forward = thr[0] > 0 and thr[1] > 0 and abs(thr[0] - thr[1]) <= float(lsb)
            still = all(abs(v) <= float(lsb) for v in thr[2:])
            if not (in_range and forward and still) or k in (0, args.samples - 1):
                check(in_range and forward and still,
                      f"sample {k}: thrusts {['%.4f' % v for v in thr]}: in [-1, 1), surge pair "
                      "positive and equal, sway and heave pairs zero")
        check(answered == args.samples, f"{answered} of {args.samples} samples answered, each with "
              "valid E2E headers and the sample index sent")
        if first is not None:
            # 860 N of surge demand from a 5 m error at start (the NTSM law's first step, as
            # auv-sim gives for this scenario) shared by two 4000 N thrusters: about 0.11.
            check(0.02 < first[0] < 0.5, f"first surge command {first[0]:.4f} is a moderate forward "
                  "thrust (0.02..0.5 of full scale), not a kick")

        k = args.samples
        peer.send_sample(k, corrupt="NavPosX")
        check(peer.receive(k, timeout_s=1.0) is None,
              f"sample {k} with a wrong CRC in NavPosX is not answered")
        for j in range(k + 1, k + 13):  # enough lockstep time for a CtrlErrors frame (500 ms)
            peer.send_sample(j)
            if peer.receive(j, timeout_s=5.0) is None:
                check(False, f"sample {j} after the corrupted one: no answer within 5 s")
                break
        else:
            check(True, f"samples {k + 1}..{k + 12} after the corrupted one are answered")
        crc_counts = [int(e["CrcErrors"]) for e in peer.errors]
        check(bool(crc_counts) and crc_counts[-1] >= 1,
              f"CtrlErrors counts the CRC error (CrcErrors over time: {crc_counts})")
        modes = [int(s["Mode"]) for s in peer.status]
        check(bool(modes) and modes[-1] == 1, f"CtrlStatus reports Running (mode 1; seen {sorted(set(modes))})")
        check(any(int(s["CrcErrorSeen"]) == 1 for s in peer.status), "CtrlStatus flags CrcErrorSeen")
        answers = [(int(a["ArmState"]), int(a["AnsweredCommand"]), int(a["Refusal"]), int(a["AnsweredSeq"]))
                   for a in peer.arm]
        check(bool(answers) and answers[-1] == (1, 1, 0, 1),
              f"CtrlArm: Armed, the Arm (sequence 1) accepted (last (state, command, refusal, seq): "
              f"{answers[-1] if answers else None})")
        # Disarm (docs/supervision.md): a zero set in the same call, and CtrlArm answers Disarmed.
        disarm = next(int(k) for k, v in dbc.by_name["SupCmd"].signal_by_name("Command").values.items()
                      if str(v) == "Disarm")  # the DBC's value table
        peer.command(disarm, 2)
        zero = peer.receive(None, timeout_s=5.0)
        check(zero is not None and all(float(v) == 0.0 for sig in zero.values()
                                       for name, v in sig.items() if name.startswith("Thr")),
              "Disarm: a zero thruster set at once (sample %s: %s)" % (
                  None if zero is None else int(zero["ThrCmd01"]["SampleIndex"]),
                  None if zero is None else [float(v) for sig in zero.values() for n, v in sig.items()
                                             if n.startswith("Thr")]))
        for _ in range(20):  # the answer may trail the zero set
            if peer.arm and int(peer.arm[-1]["AnsweredSeq"]) == 2:
                break
            peer.receive(None, timeout_s=0.1)
        last = peer.arm[-1] if peer.arm else None
        check(last is not None and (int(last["ArmState"]), int(last["AnsweredCommand"]), int(last["Refusal"]),
                                    int(last["AnsweredSeq"])) == (0, disarm, 0, 2),
              "CtrlArm: Disarmed, the Disarm (sequence 2) accepted (last (state, command, refusal, seq): %s)" % (
                  None if last is None else str((int(last["ArmState"]), int(last["AnsweredCommand"]),
                                                 int(last["Refusal"]), int(last["AnsweredSeq"])))))
        check(peer.frame_problems == 0, f"{peer.frame_problems} bad frames from the controller")
    finally:
        if ctl.poll() is None:
            ctl.send_signal(signal.SIGTERM)
        try:
            rc = ctl.wait(timeout=10)
        except subprocess.TimeoutExpired:
            ctl.kill()
            rc = ctl.wait()
        bus.shutdown()
    check(rc == 0, f"auv-ctl stops cleanly on SIGTERM (exit {rc})")
    print(f"peer_plant: {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
