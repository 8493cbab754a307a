#!/usr/bin/env python3
"""Cuts the dataset slices the tests use (README, "Data") out of full public downloads.

Usage: scripts/data/cut-slices.py FROM OUT
FROM holds the downloads unpacked in their own layouts, under the same folder names as the slices:
  kitti/raw/2011_09_26/                 2011_09_26_drive_0013_sync.zip and 2011_09_26_calib.zip
  kitti/odometry/dataset/               data_odometry_gray.zip (sequences 00, 03), data_odometry_poses.zip
  euroc/V1_01_easy/, euroc/V1_02_medium/  the ASL-format zips (mav0/...)
  tum/rgbd_dataset_freiburg3_teddy/, tum/rgbd_dataset_freiburg1_xyz/, tum/rgbd_dataset_freiburg2_desk/  tgz
  uzh-fpv/indoor_forward_5_snapdragon/  indoor_forward_5_snapdragon_with_gt.zip
  estimates/, bags/                     files of evo's test data (github.com/MichaelGrupp/evo, test/data)
Writes OUT with the same layout (then point SLAM_DATA at it). A dataset missing from FROM is named and
left out. Cutting the slices out of the slices themselves gives them back unchanged (a CTest case checks).
"""
import os
import shutil
import sys

FROM, OUT = sys.argv[1], sys.argv[2]
missing = []


def src(*parts):
    return os.path.join(FROM, *parts)


def dst(*parts):
    path = os.path.join(OUT, *parts)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    return path


def have(*parts):
    if os.path.exists(src(*parts)):
        return True
    missing.append(os.path.join(*parts))
    return False


def copy(*parts):
    if os.path.isdir(src(*parts)):
        shutil.copytree(src(*parts), dst(*parts), dirs_exist_ok=True)
    else:
        shutil.copyfile(src(*parts), dst(*parts))


def lines(*parts):
    with open(src(*parts), newline="") as f:
        return f.readlines()


def write(parts, rows):
    with open(dst(*parts), "w", newline="") as f:
        f.writelines(rows)


def head(parts, n):
    write(parts, lines(*parts)[:n])


def window(parts, first, last, stamp, comment="#"):
    """Keeps comment lines and the rows whose stamp(row) lies in [first, last]."""
    write(parts, [r for r in lines(*parts) if r.startswith(comment) or first <= stamp(r) <= last])


def kitti_raw():
    day = ("kitti", "raw", "2011_09_26")
    drive = day + ("2011_09_26_drive_0013_sync",)
    if not have(*drive):
        return
    for calib in ("calib_cam_to_cam.txt", "calib_imu_to_velo.txt", "calib_velo_to_cam.txt"):
        copy(*day, calib)
    frames = range(40)  # frames 0-39
    for sensor, ext in (("image_00", "png"), ("image_01", "png"), ("oxts", "txt"), ("velodyne_points", "bin")):
        for i in frames:
            copy(*drive, sensor, "data", f"{i:010d}.{ext}")
        for stamps in ("timestamps.txt", "timestamps_start.txt", "timestamps_end.txt"):
            if os.path.exists(src(*drive, sensor, stamps)):
                head(drive + (sensor, stamps), len(frames))
    copy(*drive, "oxts", "dataformat.txt")


def kitti_odometry():
    base = ("kitti", "odometry", "dataset")
    if not have(*base):
        return
    seq = base + ("sequences", "03")
    copy(*seq, "calib.txt")
    for cam in ("image_0", "image_1"):
        for i in range(5):
            copy(*seq, cam, f"{i:06d}.png")
    head(base + ("poses", "03.txt"), 5)
    copy(*base, "poses", "00.txt")
    copy(*base, "sequences", "00", "times.txt")


def ns(row):
    return int(row.split(",")[0])


def euroc_tum(rows):
    """EuRoC's state_groundtruth_estimate0/data.csv (ns; p; q w first) as TUM rows (s; p; q x y z w)."""
    out = ["# timestamp(s) tx ty tz qx qy qz qw\n"]
    for r in rows:
        if r.startswith("#"):
            continue
        v = r.strip().split(",")
        t = int(v[0])
        out.append(f"{t // 10**9}.{(t % 10**9) // 10**4:05d} " + " ".join(f"{float(x):.6f}" for x in v[1:4] + v[5:8] + v[4:5]) + "\n")
    return out


def euroc():
    seq = ("euroc", "V1_01_easy")
    mav = seq + ("mav0",)
    first, last = 1403715274312143104, 1403715275762142976  # the 30 stereo pairs
    if have(*mav):
        copy(*seq, "LICENSE.md") if os.path.exists(src(*seq, "LICENSE.md")) else None
        copy(*mav, "body.yaml")
        copy(*mav, "imu0", "sensor.yaml")
        for cam in ("cam0", "cam1"):
            copy(*mav, cam, "sensor.yaml")
            window(mav + (cam, "data.csv"), first, last, ns)
            for r in lines(*mav, cam, "data.csv"):
                if not r.startswith("#") and first <= ns(r) <= last:
                    copy(*mav, cam, "data", r.strip().split(",")[1])
        window(mav + ("imu0", "data.csv"), first - 500_000_000, last + 500_000_000, ns)
        gt = mav + ("state_groundtruth_estimate0",)
        copy(*gt, "sensor.yaml")
        if os.path.exists(src(*gt, "groundtruth_tum.txt")):  # a slice already (cut from itself)
            copy(*gt, "groundtruth_tum.txt")
            copy(*seq, "groundtruth_full_tum.txt")
        elif have(*gt, "data.csv"):
            full = euroc_tum(lines(*gt, "data.csv"))
            write(seq + ("groundtruth_full_tum.txt",), full)
            keep = lambda r: (first - 1e8) / 1e9 <= float(r.split()[0]) <= (last + 1e8) / 1e9
            write(gt + ("groundtruth_tum.txt",), [r for r in full if r.startswith("#") or keep(r)])
    if have("euroc", "V1_02_medium", "mav0", "state_groundtruth_estimate0", "data.csv"):
        copy("euroc", "V1_02_medium", "mav0", "state_groundtruth_estimate0", "data.csv")


def seconds(row):
    return float(row.split()[0])


def tum():
    teddy = ("tum", "rgbd_dataset_freiburg3_teddy")
    if have(*teddy):
        first, last = 1341841873.405959, 1341841878.762802  # RGB frames 5-164 (1-4 precede ground truth)
        window(teddy + ("rgb.txt",), first, last, seconds)
        window(teddy + ("depth.txt",), first - 0.02, last + 0.02, seconds)
        window(teddy + ("groundtruth.txt",), first, last + 0.05, seconds)
        for listing in ("rgb.txt", "depth.txt"):
            for r in lines(*teddy, listing):
                if not r.startswith("#"):
                    copy(*teddy, r.split()[1])
    for seq in ("rgbd_dataset_freiburg1_xyz", "rgbd_dataset_freiburg2_desk"):
        if have("tum", seq, "groundtruth.txt"):
            copy("tum", seq, "groundtruth.txt")


def whole_files():
    if have("uzh-fpv", "indoor_forward_5_snapdragon", "indoor_forward_5_snapdragon_with_gt.txt"):
        copy("uzh-fpv", "indoor_forward_5_snapdragon", "indoor_forward_5_snapdragon_with_gt.txt")
    for folder in ("estimates", "bags"):
        if have(folder):
            copy(folder)


for cut in (kitti_raw, kitti_odometry, euroc, tum, whole_files):
    cut()
for m in missing:
    print(f"cut-slices: not in {FROM}: {m} (left out)", file=sys.stderr)
print(f"cut-slices: wrote {OUT}" + (f" ({len(missing)} left out)" if missing else ""))
