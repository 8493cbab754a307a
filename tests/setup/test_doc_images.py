#!/usr/bin/env python3
"""Every picture README.md and docs/*.md show is in the repository and is a PNG (or SVG) a browser can
show: PNG signature, an IHDR of at least 200 x 100 pixels, and an IEND; relative paths from the page."""
import pathlib
import re
import struct
import sys

root = pathlib.Path(sys.argv[1])
pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
seen, bad = 0, []
for page in pages:
    for target in re.findall(r"!\[[^\]]*\]\(([^)\s]+)", page.read_text()):
        if re.match(r"[a-z]+://", target):
            bad.append(f"{page.name}: {target}: pictures come from the repository, not the network")
            continue
        path = (page.parent / target).resolve()
        seen += 1
        if not path.is_file():
            bad.append(f"{page.name}: {target}: no such file")
            continue
        data = path.read_bytes()
        if path.suffix == ".svg":
            if b"<svg" not in data[:4096]:
                bad.append(f"{page.name}: {target}: not an SVG")
            continue
        if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR" or not data.endswith(b"IEND\xaeB`\x82"):
            bad.append(f"{page.name}: {target}: not a whole PNG")
            continue
        width, height = struct.unpack(">II", data[16:24])
        if width < 200 or height < 100:
            bad.append(f"{page.name}: {target}: {width} x {height} px")
for b in bad:
    print("doc images:", b, file=sys.stderr)
if seen == 0:
    print("doc images: no picture found in README.md or docs/*.md", file=sys.stderr)
    sys.exit(1)
print(f"doc images: {seen} pictures, {len(bad)} bad")
sys.exit(1 if bad else 0)
