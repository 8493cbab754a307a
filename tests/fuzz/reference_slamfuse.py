#!/usr/bin/python3
"""Independent expected bytes of SLAMFuse's camera filters (Debian's python3-opencv and numpy).

SLAMFuse's CameraSensor::Enhance (image_filter branch; docs/fuzz-config.md, "SLAMFuse's format") applies
a frame's camera filters in order to the 8-bit image, with the settings held as C++ floats:

    blur        cv::blur with a kernel_size x kernel_size box
    brightness  Mat::convertTo(alpha 1, beta brightness): float arithmetic, rounded half to even, saturated
    contrast    F = 259 (C + 255) / (255 (259 - C)) as a float, F (I - 128) + 128 in float, rounded half
                to even and saturated (the issue's statement of SLAMFuse's code at 4d93b6d)
    noise       cv::randn into an image of the same 8-bit type (draws saturate: negative ones become 0),
                then a saturating add; here OpenCV's generator is seeded (cv2.setRNGSeed) where SLAMFuse
                leaves it as it is

blur and noise are OpenCV's own calls; brightness and contrast are written out in numpy float32, not
with OpenCV. Each case runs on a real frame of $SLAM_DATA (TUM fr3/teddy RGB, 3 channels as read;
EuRoC V1_01_easy cam0, mono) and records the SHA-256 of the whole result and the bytes of a small crop (hex, row by row, channels interleaved).
Writes tests/fuzz/reference_slamfuse.json:

    /usr/bin/python3 tests/fuzz/reference_slamfuse.py [SLAM_DATA] > tests/fuzz/reference_slamfuse.json
"""
import hashlib
import json
import os
import sys

import cv2
import numpy as np

DATA = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("SLAM_DATA", "../shared/data")
IMAGES = {"tum": ("tum/rgbd_dataset_freiburg3_teddy/rgb/1341841873.405959.png", cv2.IMREAD_COLOR),
          "euroc": ("euroc/V1_01_easy/mav0/cam0/data/1403715274312143104.png", cv2.IMREAD_GRAYSCALE)}
CROP = (200, 300, 8, 6)  # x, y, width, height


def saturate(x):
    return np.clip(np.rint(x), 0, 255).astype(np.uint8)  # np.rint: half to even, as cvRound


def apply(img, name, s, seed):
    if name == "blur":
        return cv2.blur(img, (s["kernel_size"], s["kernel_size"]))
    if name == "brightness":
        return saturate(img.astype(np.float32) + np.float32(s["brightness"]))
    if name == "contrast":
        c = float(np.float32(s["contrast"]))
        f = np.float32(259.0 * (c + 255.0) / (255.0 * (259.0 - c)))
        return saturate(f * (img.astype(np.float32) - np.float32(128)) + np.float32(128))
    if name == "noise":
        cv2.setRNGSeed(seed)
        noise = np.zeros_like(img)
        channels = 1 if img.ndim == 2 else img.shape[2]
        mean, std = float(np.float32(s["mean"])), float(np.float32(s["standard_deviation"]))
        if channels == 1:
            cv2.randn(noise, mean, std)
        else:
            cv2.randn(noise, (mean,) * channels, (std,) * channels)
        return cv2.add(img, noise)
    return img  # "nothing" and any other name: skipped


# (image, filters in order, settings as in a SLAMFuse config, seed of the noise)
CASES = [
    ("tum", ["blur", "noise"], {"kernel_size": 5, "mean": 100, "standard_deviation": 10}, 7),  # enhance_config.json, id 1
    ("tum", ["brightness"], {"brightness": 50}, 0),  # enhance_config.json, ids 2-5
    ("tum", ["nothing", "contrast"], {"contrast": 100}, 0),  # enhance_config.json, id 100
    ("tum", ["brightness"], {"brightness": 100}, 0),  # enhance_config_new.json
    ("tum", ["brightness"], {"brightness": -20.5}, 0),  # every sum a tie: half to even
    ("tum", ["contrast"], {"contrast": -37.3}, 0),
    ("tum", ["contrast", "blur", "brightness"], {"contrast": 60, "kernel_size": 3, "brightness": -30}, 0),
    ("euroc", ["noise"], {"mean": 0, "standard_deviation": 20}, 1234567),
    ("euroc", ["blur"], {"kernel_size": 10}, 0),  # even box: OpenCV's anchor at the centre rounds down
]

cases = []
for image, filters, settings, seed in CASES:
    path, mode = IMAGES[image]
    img = cv2.imread(os.path.join(DATA, path), mode)
    assert img is not None, path
    for name in filters:
        img = apply(img, name, settings, seed)
    x, y, w, h = CROP
    cases.append({"image": path, "channels": 1 if img.ndim == 2 else img.shape[2], "filters": filters,
                  "settings": settings, "seed": seed, "sha256": hashlib.sha256(np.ascontiguousarray(img).tobytes()).hexdigest(),
                  "crop": {"x": x, "y": y, "width": w, "height": h, "hex": img[y:y + h, x:x + w].tobytes().hex()}})

json.dump({"generator": "tests/fuzz/reference_slamfuse.py", "opencv": cv2.__version__, "cases": cases}, sys.stdout, indent=1)
sys.stdout.write("\n")
