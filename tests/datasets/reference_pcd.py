#!/usr/bin/env python3
"""PCD files written and checked independently of slamfuse and PCL, from the format's definition
(pointclouds.org, "The PCD (Point Cloud Data) file format"; binary_compressed as PCL writes it: the
fields one after another (all x, then all y, ...), LZF-compressed, behind two u32: compressed size and
uncompressed size). LZF is liblzf's format: a control byte c < 32 starts a run of c + 1 literal bytes;
else its top 3 bits are a length L (7: add the next byte) and a back-reference copies L + 2 bytes from
((c & 31) << 8 | next byte) + 1 bytes back.

  reference_pcd.py write DIR
      DIR/pcd/SEC_NSEC.pcd: scan 0 DATA ascii, scan 1 DATA binary, scan 2 DATA binary_compressed, each with
      a different field layout; prints the points a reader must return (NaN and all-zero points left out):
      "scan stamp_ns x y z intensity time ring", values as float32 (%.9g), time in s after the stamp.
  reference_pcd.py check-export PCD_DIR VELODYNE_DIR FIRST LAST
      the files slam-convert export --clouds wrote for KITTI raw frames FIRST..LAST: names FRAME-SEC_NSEC.pcd
      with the stamps of VELODYNE_DIR/timestamps.txt, the header of a DATA binary PCD of 24-byte points,
      and x y z intensity equal to the frame's .bin file, point for point.
"""
import calendar
import math
import os
import random
import re
import struct
import sys


def lzf_compress(data):
    """A greedy LZF compressor: the longest match found through a table of 3-byte prefixes."""
    out, literal, table, i, n = bytearray(), bytearray(), {}, 0, len(data)

    def flush():
        for k in range(0, len(literal), 32):
            chunk = literal[k:k + 32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
        literal.clear()

    while i < n:
        ref = table.get(bytes(data[i:i + 3])) if i + 3 <= n else None
        if i + 3 <= n:
            table[bytes(data[i:i + 3])] = i
        if ref is not None and i - ref - 1 < 8192:
            length = 3
            while i + length < n and length < 264 and data[ref + length] == data[i + length]:
                length += 1
            flush()
            off, code = i - ref - 1, length - 2
            if code < 7:
                out.append((code << 5) | (off >> 8))
            else:
                out.append((7 << 5) | (off >> 8))
                out.append(code - 7)
            out.append(off & 0xFF)
            i += length
        else:
            literal.append(data[i])
            i += 1
    flush()
    return bytes(out)


def lzf_decompress(data, size):
    out, i = bytearray(), 0
    while i < len(data):
        c = data[i]
        i += 1
        if c < 32:
            out.extend(data[i:i + c + 1])
            i += c + 1
            continue
        length = c >> 5
        if length == 7:
            length += data[i]
            i += 1
        start = len(out) - (((c & 31) << 8) | data[i]) - 1
        i += 1
        for k in range(length + 2):  # byte by byte: a reference may overlap what it writes
            out.append(out[start + k])
    assert len(out) == size, (len(out), size)
    return bytes(out)


def f32(v):
    return struct.unpack("<f", struct.pack("<f", v))[0]


PACK = {("F", 4): "f", ("F", 8): "d", ("U", 1): "B", ("U", 2): "H", ("U", 4): "I", ("U", 8): "Q",
        ("I", 1): "b", ("I", 2): "h", ("I", 4): "i", ("I", 8): "q"}


def header(fields, n, data):
    names = " ".join(f[0] for f in fields)
    sizes = " ".join(str(f[2]) for f in fields)
    types = " ".join(f[1] for f in fields)
    counts = " ".join(str(f[3]) for f in fields)
    return (f"# .PCD v0.7 - written by reference_pcd.py\nVERSION 0.7\nFIELDS {names}\nSIZE {sizes}\n"
            f"TYPE {types}\nCOUNT {counts}\nWIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\n"
            f"DATA {data}\n").encode()


def write_scans(folder):
    rng = random.Random(20261223)
    os.makedirs(os.path.join(folder, "pcd"), exist_ok=True)
    expected = []
    # (name, TYPE, SIZE, COUNT); the value of each point comes from value(field, point).
    layouts = [
        ("ascii", [("x", "F", 4, 1), ("y", "F", 4, 1), ("z", "F", 4, 1), ("intensity", "F", 4, 1),
                   ("t", "U", 4, 1), ("ring", "U", 2, 1)]),
        ("binary", [("x", "F", 8, 1), ("y", "F", 8, 1), ("z", "F", 8, 1), ("_", "U", 1, 4),
                    ("intensity", "U", 2, 1), ("ring", "U", 2, 1), ("timestamp", "U", 8, 1)]),
        ("binary_compressed", [("x", "F", 4, 1), ("y", "F", 4, 1), ("z", "F", 4, 1),
                               ("normal", "F", 4, 3), ("intensity", "F", 4, 1), ("time", "F", 4, 1),
                               ("ring", "U", 2, 1)]),
    ]
    for scan, (data, fields) in enumerate(layouts):
        stamp = 1_583_836_591_000_000_000 + scan * 100_000_000 + 182_590_976
        n = 40 + 7 * scan
        rows = []
        for i in range(n):
            x, y, z = (rng.uniform(-30, 30) for _ in range(3))
            if i == 5:
                x, y, z = 0.0, 0.0, 0.0  # no return: left out
            if i == 9 and data != "binary":
                x = float("nan")  # left out
            ring = i % 16
            dt_ns = 1000 * rng.randrange(0, 100_000)  # within 0.1 s
            intensity = (rng.randrange(0, 4096) if data == "binary" else f32(rng.uniform(0, 255)) if data == "ascii"
                         else 10.0 * rng.randrange(0, 4))  # few values: the compressed scan has repeats
            row = {"x": x, "y": y, "z": z, "intensity": intensity, "ring": ring, "t": dt_ns,
                   "timestamp": stamp + dt_ns, "time": f32(dt_ns * 1e-9),
                   "normal": [0.0, 0.0, 1.0], "_": [0, 0, 0, 0]}
            for k in ("x", "y", "z"):
                row[k] = row[k] if data == "binary" else f32(row[k])  # as stored: doubles in the binary scan
            rows.append(row)
            if math.isnan(x) or (x == 0 and y == 0 and z == 0):
                continue
            expected.append((scan, stamp, f32(x), f32(y), f32(z), f32(intensity), dt_ns * 1e-9, ring))

        def values(row, field):
            v = row[field[0]]
            return v if isinstance(v, list) else [v]

        if data == "ascii":
            body = bytearray()
            for row in rows:
                words = []
                for f in fields:
                    for v in values(row, f):
                        words.append("nan" if isinstance(v, float) and math.isnan(v)
                                     else "%.9g" % v if f[1] == "F" else str(v))
                body += (" ".join(words) + "\n").encode()
        else:
            planes = []  # binary: point after point; binary_compressed: field after field
            for f in fields:
                code = "<" + PACK[(f[1], f[2])] * f[3]
                planes.append([struct.pack(code, *values(row, f)) for row in rows])
            if data == "binary":
                body = b"".join(b"".join(p[i] for p in planes) for i in range(n))
            else:
                raw = b"".join(b"".join(p) for p in planes)
                packed = lzf_compress(raw)
                assert lzf_decompress(packed, len(raw)) == raw
                assert len(packed) < len(raw), "the data should compress (back-references used)"
                body = struct.pack("<II", len(packed), len(raw)) + packed
        name = os.path.join(folder, "pcd", "%d_%09d.pcd" % (stamp // 10**9, stamp % 10**9))
        with open(name, "wb") as f:
            f.write(header(fields, n, data) + body)
    for e in expected:
        print("%d %d %.9g %.9g %.9g %.9g %.9g %d" % e)


def kitti_stamp_ns(line):
    """'2011-09-26 13:10:51.158069617' (UTC) to integer ns since 1970."""
    m = re.fullmatch(r"(\d+)-(\d+)-(\d+) (\d+):(\d+):(\d+)\.(\d+)", line.strip())
    y, mo, d, h, mi, s = (int(g) for g in m.groups()[:6])
    frac = (m.group(7) + "000000000")[:9]
    return calendar.timegm((y, mo, d, h, mi, s)) * 10**9 + int(frac)


def check_export(pcd_dir, velodyne_dir, first, last):
    stamps = [kitti_stamp_ns(l) for l in open(os.path.join(velodyne_dir, "timestamps.txt")) if l.strip()]
    files = sorted(os.listdir(pcd_dir))
    want = ["%06d-%d_%09d.pcd" % (k, stamps[k] // 10**9, stamps[k] % 10**9) for k in range(first, last + 1)]
    if files != want:
        sys.exit("check-export: files %s, expected %s" % (files, want))
    for k, name in zip(range(first, last + 1), files):
        blob = open(os.path.join(pcd_dir, name), "rb").read()
        raw = open(os.path.join(velodyne_dir, "data", "%010d.bin" % k), "rb").read()
        pts = [struct.unpack_from("<4f", raw, 16 * i) for i in range(len(raw) // 16)]
        n = len(pts)
        head = (f"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity time ring _\n"
                f"SIZE 4 4 4 4 4 2 1\nTYPE F F F F F U U\nCOUNT 1 1 1 1 1 1 2\nWIDTH {n}\nHEIGHT 1\n"
                f"VIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary\n").encode()
        if not blob.startswith(head):
            sys.exit("check-export: %s: header\n%r\nexpected\n%r" % (name, blob[:len(head) + 40], head))
        body = blob[len(head):]
        if len(body) != 24 * n:
            sys.exit("check-export: %s: %d payload bytes, expected 24 x %d" % (name, len(body), n))
        for i, p in enumerate(pts):
            x, y, z, intensity, t, ring = struct.unpack_from("<5fH", body, 24 * i)
            if (x, y, z, intensity) != p or not (-0.2 < t < 0.2) or ring > 63:
                sys.exit("check-export: %s point %d: %s, the .bin has %s" % (name, i, (x, y, z, intensity, t, ring), p))
        print("%s: %d points" % (name, n))


if __name__ == "__main__":
    if sys.argv[1:2] == ["write"]:
        write_scans(sys.argv[2])
    elif sys.argv[1:2] == ["check-export"]:
        check_export(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
    else:
        sys.exit(__doc__)
