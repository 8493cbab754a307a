#!/usr/bin/python3
"""Independent reference for encoded images: the pixels OpenCV's Python binding reads from image files.

Usage: /usr/bin/python3 reference_pixels.py MODE FILE...  with MODE gray (cv2.IMREAD_GRAYSCALE), rgb (cv2.IMREAD_COLOR,
channels turned to R, G, B) or depth16 (cv2.IMREAD_ANYDEPTH, must be 16-bit). Prints one line a file:
WIDTH HEIGHT SHA256 of the rows of pixels, packed, little-endian for 16-bit, and the file's size in bytes.
"""
import hashlib
import os
import sys

import cv2
import numpy as np

FLAGS = {"gray": cv2.IMREAD_GRAYSCALE, "rgb": cv2.IMREAD_COLOR, "depth16": cv2.IMREAD_ANYDEPTH}


def main():
    mode, files = sys.argv[1], sys.argv[2:]
    for path in files:
        img = cv2.imread(path, FLAGS[mode])
        if img is None:
            sys.exit(f"{path}: unreadable")
        if mode == "rgb":
            img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
        if mode == "depth16" and img.dtype != np.uint16:
            sys.exit(f"{path}: not 16-bit")
        data = np.ascontiguousarray(img).astype(img.dtype.newbyteorder("<")).tobytes()
        print(img.shape[1], img.shape[0], hashlib.sha256(data).hexdigest(), os.path.getsize(path))


if __name__ == "__main__":
    main()
