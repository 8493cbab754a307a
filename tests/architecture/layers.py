#!/usr/bin/env python3
"""Checks the include rules of docs/architecture.md: each folder of lib/ includes only the folders it may.
Usage: layers.py SOURCE_DIR. Prints each forbidden include (file:line) and exits 1 if there is one."""
import os
import re
import sys

# What each lib/ folder may include besides itself (docs/architecture.md, "Folders and what each may
# include"); "slamfuse" is the generated version header.
ALLOWED = {
    "stream": {"modules"},
    "modules": set(),
    "errors": {"stream"},
    "geometry": {"stream", "errors"},
    "algorithm": {"modules", "stream", "errors"},
    "algorithms": {"modules", "algorithm", "geometry", "stream", "errors"},
    "run": {"algorithm", "stream", "errors", "slamfuse"},
    "bag": {"modules", "geometry", "stream"},
    "datasets": {"modules", "bag", "geometry", "stream", "errors"},
    "fuzz": {"modules", "geometry", "stream", "errors"},
    "eval": {"modules", "geometry", "stream", "errors"},
    "plot": {"eval", "geometry", "stream", "errors"},
    "diagnose": {"modules", "plot", "eval", "geometry", "stream", "errors"},
    "cli": {"errors", "stream", "slamfuse"},
}

root = os.path.join(sys.argv[1], "lib")
bad = []
for folder in sorted(os.listdir(root)):
    if not os.path.isdir(os.path.join(root, folder)):
        continue
    if folder not in ALLOWED:
        bad.append(f"lib/{folder}/: a folder docs/architecture.md does not place")
        continue
    for dirpath, _, files in os.walk(os.path.join(root, folder)):
        for name in files:
            if not name.endswith((".hpp", ".cpp")):
                continue
            path = os.path.join(dirpath, name)
            for number, line in enumerate(open(path, encoding="utf-8"), 1):
                m = re.match(r'\s*#\s*include\s+"([A-Za-z_]+)/', line)
                if m and m.group(1) != folder and m.group(1) not in ALLOWED[folder]:
                    bad.append(f"{os.path.relpath(path, sys.argv[1])}:{number}: lib/{folder} may not include {m.group(1)}/")
for line in bad:
    print(line)
print(f"layers: {len(bad)} forbidden include(s)" if bad else "layers: every include follows docs/architecture.md")
sys.exit(1 if bad else 0)
