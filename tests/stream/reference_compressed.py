#!/usr/bin/env python3
"""Independent reference for cut compressed streams: how many whole records (the end record not counted)
the decompressible part of a cut .gz/.xz/.zst file holds.

Usage: reference_compressed.py FORMAT CUT_FILE
FORMAT is gzip, xz or zstd. gzip and xz are decompressed with Python's zlib and lzma modules, which return
every byte they can decode from a cut input; zstd (no module in Debian 12's Python) with the zstd tool, which
writes what it decoded before it reports the cut. The records are then walked as docs/stream-format.md
describes them: a 64-byte file header, then per record a 64-byte header with the type (u32 at 0) and the
payload size (u64 at 8), and the payload padded to 64 bytes. Prints the count and the decoded byte count."""
import lzma
import struct
import subprocess
import sys
import zlib

END = 0x0003


def decodable(fmt, data):
    if fmt == "gzip":
        out, rest = b"", data
        while rest:  # members one after another, as gzip -d reads them
            d = zlib.decompressobj(wbits=31)
            out += d.decompress(rest)
            if not d.eof:
                break
            rest = d.unused_data
        return out
    if fmt == "xz":
        d = lzma.LZMADecompressor(format=lzma.FORMAT_XZ)
        return d.decompress(data)
    if fmt == "zstd":
        return subprocess.run(["zstd", "-dc"], input=data, capture_output=True).stdout
    raise SystemExit(f"unknown format {fmt}")


def whole_records(stream):
    at, count = 64, 0
    while at + 64 <= len(stream):
        kind, _flags, size = struct.unpack_from("<IIQ", stream, at)
        end = at + 64 + (size + 63) // 64 * 64
        if end > len(stream) or kind == END:
            break
        count += 1
        at = end
    return count


def main():
    fmt, path = sys.argv[1], sys.argv[2]
    with open(path, "rb") as f:
        stream = decodable(fmt, f.read())
    print(whole_records(stream), len(stream))


if __name__ == "__main__":
    main()
