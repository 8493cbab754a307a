#!/usr/bin/env python3
"""Prints the estimated-pose records of a slamfuse stream (frame, stamp, payload hex), one a line:
an independent reader of the format (docs/stream-format.md) for comparing runs byte for byte."""
import struct
import sys

data = open(sys.argv[1], "rb").read()
pos = 64  # the file header
while pos + 64 <= len(data):
    rtype, _flags, size, _seq, frame, stamp, _sensor = struct.unpack_from("<IIQQQqH", data, pos)
    payload = data[pos + 64 : pos + 64 + size]
    if rtype == 0x0015:
        print(frame, stamp, payload.hex())
    pos += 64 + (size + 63) // 64 * 64
