#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The bus's E2E CRC for the Python tools, from its definition (docs/protocol.md): CRC-8 SAE
J1850 (polynomial 0x1D, init 0xFF, xor-out 0xFF) over [data id low, data id high, bytes 1..7].

Bit by bit from the polynomial, not from the firmware's table, so that the tools that check the
firmware's frames (dbc_check.py, peer_plant.py, auv-log, tests/cli/check_auv_log.py) check it
against an independent computation. No dependencies beyond the standard library.

As a program, the CRC a frame must carry in byte 0, for a test engineer writing frames by hand:

  e2e_ref.py DATA_ID FRAME      e.g. e2e_ref.py 0xA100 0001102700000500
                              (NavPosX: counter 1, x = 1 m, sample 5)

DATA_ID: the message's data id (decimal or 0x hex, 0..65535; docs/protocol.md's table). FRAME:
the frame's 8 bytes in hex (byte 0 is ignored), or bytes 1..7 (14 hex digits). Prints the CRC
as 0xNN; bad input is an error with exit 2.
"""
import signal
import sys

POLY = 0x1D
INIT = 0xFF
XOR_OUT = 0xFF


def crc8_sae_j1850(data):
    """CRC-8 SAE J1850 of the bytes in data (any iterable of ints 0..255)."""
    crc = INIT
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ POLY) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ XOR_OUT


def e2e_crc(data_id, frame_bytes):
    """The E2E CRC of a frame of the message with data_id (0..65535): over the id's two bytes,
    low first, and bytes 1..7 of the frame (byte 0 is where the CRC goes)."""
    return crc8_sae_j1850(bytes([data_id & 0xFF, data_id >> 8]) + bytes(frame_bytes[1:8]))


def main(argv):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet under `| head`, as a C tool is
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(argv) != 3:
        print("usage: e2e_ref.py DATA_ID FRAME (e2e_ref.py --help)", file=sys.stderr)
        return 2
    try:
        data_id = int(argv[1], 0)
        frame = bytes.fromhex(argv[2])
    except ValueError as e:
        print(f"e2e_ref.py: {e}", file=sys.stderr)
        return 2
    if not 0 <= data_id <= 0xFFFF:
        print(f"e2e_ref.py: data id {argv[1]} outside 0..65535", file=sys.stderr)
        return 2
    if len(frame) == 7:
        frame = bytes(1) + frame
    if len(frame) != 8:
        print(f"e2e_ref.py: {len(frame)} bytes; a frame is 8 (or bytes 1..7: 7)", file=sys.stderr)
        return 2
    print(f"0x{e2e_crc(data_id, frame):02X}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
