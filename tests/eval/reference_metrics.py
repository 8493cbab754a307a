#!/usr/bin/python3
"""Independent reference values for the slam-eval tests (Python 3 + numpy, nothing of slamfuse).

Implements evo's association, Umeyama alignment, APE and RPE, TUM associate.py's greedy matching, and the
KITTI devkit's segment errors, straight from their published definitions (loops where the reference tools
loop), on the real trajectories in $SLAM_DATA. Writes tests/eval/reference_values.json:

    /usr/bin/python3 tests/eval/reference_metrics.py [SLAM_DATA] > tests/eval/reference_values.json

One case alone (TUM files, slam-eval's defaults: nearest stamps within 0.01 s, SE(3), RPE per frame), the
whole-process baseline of scripts/bench-startup.sh:

    /usr/bin/python3 tests/eval/reference_metrics.py --one GT EST

Each case gives slam-eval arguments (paths relative to SLAM_DATA), the expected JSON values (`expect`,
rotation angles by atan2 as docs/metrics.md defines them) and `evo_rotation`: the rotation metrics with
evo's and the devkit's acos of the trace, the same on rotation matrices from quaternions but not on the
KITTI files' 3x4 matrices, which are orthonormal only to their printed digits (see docs/metrics.md).
"""
import json
import math
import os
import sys
from decimal import Decimal

import numpy as np

ONE = len(sys.argv) == 4 and sys.argv[1] == "--one"
DATA = sys.argv[1] if len(sys.argv) > 1 and not ONE else os.environ.get("SLAM_DATA", "../shared/data")


def ns(text):
    return int((Decimal(text) * 1_000_000_000).to_integral_value(rounding="ROUND_HALF_UP"))


def quat_matrix(qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def pose(R, t):
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


def rows(path):
    for line in open(os.path.join(DATA, path)):
        if line.strip() and not line.lstrip().startswith("#"):
            yield line.replace(",", " ").split()


def read_tum(path):
    stamps, poses = [], []
    for f in rows(path):
        t = ns(f[0])
        if stamps and t == stamps[-1]:
            continue  # duplicate stamp: the first pose counts
        v = [float(x) for x in f[1:8]]
        stamps.append(t)
        poses.append(pose(quat_matrix(v[3], v[4], v[5], v[6]), v[0:3]))
    return np.array(stamps, dtype=np.int64), poses


def read_euroc(path):
    stamps, poses = [], []
    for f in rows(path):
        v = [float(x) for x in f[1:8]]
        t = int(f[0])
        if stamps and t == stamps[-1]:
            continue
        stamps.append(t)
        poses.append(pose(quat_matrix(v[4], v[5], v[6], v[3]), v[0:3]))
    return np.array(stamps, dtype=np.int64), poses


def read_kitti(path, times=None):
    poses = []
    for f in rows(path):
        m = np.array([float(x) for x in f]).reshape(3, 4)
        poses.append(np.vstack([m, [0, 0, 0, 1]]))
    stamps = None
    if times:
        stamps = np.array([ns(f[0]) for f in rows(times)], dtype=np.int64)
    return stamps, poses


def read_bag(path, topic):
    """ROS 1 bag 2.0, uncompressed chunks, geometry_msgs/PoseStamped on `topic`."""
    import struct
    blob = open(os.path.join(DATA, path), "rb").read()
    assert blob.startswith(b"#ROSBAG V2.0\n")

    def fields(h):
        out, i = {}, 0
        while i < len(h):
            (n,) = struct.unpack_from("<I", h, i)
            k, v = h[i + 4:i + 4 + n].split(b"=", 1)
            out[k] = v
            i += 4 + n
        return out

    conns, msgs = set(), {}

    def walk(buf):
        i = 0
        while i < len(buf):
            (hl,) = struct.unpack_from("<I", buf, i)
            h = fields(buf[i + 4:i + 4 + hl])
            (dl,) = struct.unpack_from("<I", buf, i + 4 + hl)
            data = buf[i + 8 + hl:i + 8 + hl + dl]
            i += 8 + hl + dl
            if h[b"op"] == b"\x05":
                walk(data)
            elif h[b"op"] == b"\x07" and h[b"topic"] == topic.encode():
                conns.add(h[b"conn"])
            elif h[b"op"] == b"\x02" and h[b"conn"] in conns:
                _, sec, nsec, flen = struct.unpack_from("<IIII", data, 0)
                v = struct.unpack_from("<7d", data, 16 + flen)
                t = sec * 1_000_000_000 + nsec
                if t not in msgs:
                    msgs[t] = pose(quat_matrix(v[3], v[4], v[5], v[6]), v[0:3])

    walk(blob[13:])
    stamps = sorted(msgs)
    return np.array(stamps, dtype=np.int64), [msgs[t] for t in stamps]


def associate_nearest(ts_ref, ts_est, max_dt):
    """evo sync.associate_trajectories: each stamp of the shorter list takes argmin |dt| in the longer."""
    max_ns = round(max_dt * 1e9)
    est_shorter = len(ts_est) <= len(ts_ref)
    short, long_ = (ts_est, ts_ref) if est_shorter else (ts_ref, ts_est)
    pairs = []
    for i, t in enumerate(short):
        diffs = np.abs(long_ - t)
        j = int(np.argmin(diffs))
        if diffs[j] <= max_ns:
            pairs.append((j, i) if est_shorter else (i, j))  # (ref index, est index)
    return pairs


def associate_greedy(ts_ref, ts_est, max_dt):
    """TUM associate.py: candidates |a - b| < max_dt sorted by (diff, a, b), taken one-to-one."""
    max_ns = round(max_dt * 1e9)
    cand = []
    for j, b in enumerate(ts_est):
        d = np.abs(ts_ref - b)
        for i in np.nonzero(d < max_ns)[0]:
            cand.append((int(d[i]), int(ts_ref[i]), int(b), int(i), j))
    cand.sort()
    used_r, used_e, pairs = set(), set(), []
    for _, _, _, i, j in cand:
        if i not in used_r and j not in used_e:
            used_r.add(i)
            used_e.add(j)
            pairs.append((i, j))
    pairs.sort(key=lambda p: p[1])
    return pairs


def slerp_matrix(Ra, Rb, f):
    """Rotation Ra exp(f log(Ra^T Rb)) via the axis-angle of the relative rotation (Rodrigues)."""
    Rr = Ra.T @ Rb
    angle = math.atan2(0.5 * np.linalg.norm([Rr[2, 1] - Rr[1, 2], Rr[0, 2] - Rr[2, 0], Rr[1, 0] - Rr[0, 1]]),
                       0.5 * (np.trace(Rr) - 1))
    if angle < 1e-12:
        return Ra
    axis = np.array([Rr[2, 1] - Rr[1, 2], Rr[0, 2] - Rr[2, 0], Rr[1, 0] - Rr[0, 1]]) / (2 * math.sin(angle))
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    a = f * angle
    return Ra @ (np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K)


def associate_interpolate(ts_ref, poses_ref, ts_est, max_dt):
    """Ground truth at each estimate stamp, when both bracketing stamps are within max_dt (or one equals)."""
    max_ns = round(max_dt * 1e9)
    out = []  # (gt pose, est index)
    for j, t in enumerate(ts_est):
        hits = np.nonzero(ts_ref == t)[0]
        if len(hits):
            out.append((poses_ref[hits[0]], j))
            continue
        before = np.nonzero(ts_ref < t)[0]
        after = np.nonzero(ts_ref > t)[0]
        if not len(before) or not len(after):
            continue
        a, b = before[-1], after[0]
        if t - ts_ref[a] > max_ns or ts_ref[b] - t > max_ns:
            continue
        f = (t - ts_ref[a]) / (ts_ref[b] - ts_ref[a])
        Pa, Pb = poses_ref[a], poses_ref[b]
        out.append((pose(slerp_matrix(Pa[:3, :3], Pb[:3, :3], f), (1 - f) * Pa[:3, 3] + f * Pb[:3, 3]), j))
    return out


def umeyama(x, y, with_scale):
    """evo geometry.umeyama_alignment: x, y are 3 x n; returns r, t, c with y ~ c r x + t."""
    m, n = x.shape
    mean_x, mean_y = x.mean(axis=1), y.mean(axis=1)
    sigma_x = 1.0 / n * (np.linalg.norm(x - mean_x[:, np.newaxis]) ** 2)
    outer_sum = np.zeros((m, m))
    for i in range(n):
        outer_sum += np.outer((y[:, i] - mean_y), (x[:, i] - mean_x))
    cov_xy = np.multiply(1.0 / n, outer_sum)
    u, d, v = np.linalg.svd(cov_xy)
    s = np.eye(m)
    if np.linalg.det(u) * np.linalg.det(v) < 0.0:
        s[m - 1, m - 1] = -1
    r = u.dot(s).dot(v)
    c = 1 / sigma_x * np.trace(np.diag(d).dot(s)) if with_scale else 1.0
    t = mean_y - np.multiply(c, r.dot(mean_x))
    return r, t, c


def se3_inverse(P):
    """evo lie.se3_inverse: [R^T, -R^T t] (evo's APE and RPE use it; the KITTI devkit inverts fully)."""
    Q = np.eye(4)
    Q[:3, :3] = P[:3, :3].T
    Q[:3, 3] = -P[:3, :3].T @ P[:3, 3]
    return Q


def align(gt, est, method, first=-1):
    n = len(est) if first < 0 else min(first, len(est))
    if method == "none":
        return est, 1.0
    if method == "origin":
        T = gt[0] @ se3_inverse(est[0])
        return [T @ P for P in est], 1.0
    x = np.array([P[:3, 3] for P in est[:n]]).T
    y = np.array([P[:3, 3] for P in gt[:n]]).T
    r, t, c = umeyama(x, y, method != "se3")
    if method == "scale":
        r, t = np.eye(3), np.zeros(3)
    out = []
    for P in est:
        Q = np.eye(4)
        Q[:3, :3] = r @ P[:3, :3]
        Q[:3, 3] = r @ (c * P[:3, 3]) + t
        out.append(Q)
    return out, c


def angle(R):
    """Rotation angle as docs/metrics.md defines it: atan2(sin, cos) with sin from the skew-symmetric part
    (R - R^T = 2 sin(angle) [axis]x) and cos from the trace."""
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return math.atan2(np.linalg.norm(w) / 2, (np.trace(R) - 1) / 2)


def evo_angle(R):
    """Rotation angle from the trace (clipped arccos), as evo's so3_log_angle and the devkit."""
    return math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))


def stats(v):
    v = np.array(v)
    return {"rmse": float(np.sqrt(np.mean(v ** 2))), "mean": float(np.mean(v)), "median": float(np.median(v)),
            "std": float(np.std(v)), "min": float(np.min(v)), "max": float(np.max(v)),
            "sse": float(np.sum(v ** 2)), "n": int(len(v))}


def ape(gt, est, angle=angle):
    t, r = [], []
    for G, P in zip(gt, est):
        E = se3_inverse(G) @ P
        t.append(np.linalg.norm(E[:3, 3]))
        r.append(math.degrees(angle(E[:3, :3])))
    return stats(t), stats(r)


def pairs_by_quantity(acc, delta, all_pairs, tol_rel=0.1):
    """evo filters.filter_pairs_by_path, on an accumulated quantity."""
    if all_pairs:
        pairs = []
        for i in range(len(acc) - 1):
            rest = acc[i + 1:] - acc[i]
            k = int(np.argmin(np.abs(rest - delta)))
            if abs(rest[k] - delta) > tol_rel * delta:
                continue
            pairs.append((i, i + 1 + k))
        return pairs
    ids, current = [], 0.0
    for i in range(len(acc)):
        current += acc[i] - (acc[i - 1] if i else acc[0])
        if current >= delta:
            ids.append(i)
            current = 0.0
    return list(zip(ids, ids[1:]))


def rpe_pairs(est, stamps, delta, unit, all_pairs):
    n = len(est)
    if unit == "f":
        d = int(delta)
        if all_pairs:
            return [(i, i + d) for i in range(n) if i + d < n]
        ids = list(range(0, n, d))
        return list(zip(ids, ids[1:]))
    if unit == "m":
        steps = [0.0] + [np.linalg.norm(est[k][:3, 3] - est[k - 1][:3, 3]) for k in range(1, n)]
    elif unit == "s":
        steps = [0.0] + [(stamps[k] - stamps[k - 1]) * 1e-9 for k in range(1, n)]
    else:
        steps = [0.0] + [math.degrees(angle(est[k - 1][:3, :3].T @ est[k][:3, :3])) for k in range(1, n)]
    return pairs_by_quantity(np.cumsum(steps), delta, all_pairs)


def rpe(gt, est, pairs, angle=angle):
    t, r = [], []
    for i, j in pairs:
        E = se3_inverse(se3_inverse(gt[i]) @ gt[j]) @ (se3_inverse(est[i]) @ est[j])
        t.append(np.linalg.norm(E[:3, 3]))
        r.append(math.degrees(angle(E[:3, :3])))
    return stats(t), stats(r)


KITTI_LENGTHS = [100, 200, 300, 400, 500, 600, 700, 800]


def kitti_segments(gt, est, angle=angle):
    """evaluate_odometry.cpp calcSequenceErrors, in double precision: (len, r_err, t_err, speed)."""
    dist = [0.0]
    for i in range(1, len(gt)):
        dist.append(dist[-1] + np.linalg.norm(gt[i][:3, 3] - gt[i - 1][:3, 3]))
    errs = []
    for first in range(0, len(gt), 10):
        for L in KITTI_LENGTHS:
            last = -1
            for i in range(first, len(dist)):
                if dist[i] > dist[first] + L:
                    last = i
                    break
            if last == -1:
                continue
            dg = np.linalg.inv(gt[first]) @ gt[last]
            de = np.linalg.inv(est[first]) @ est[last]
            E = np.linalg.inv(de) @ dg
            num_frames = last - first + 1
            errs.append((L, angle(E[:3, :3]) / L, np.linalg.norm(E[:3, 3]) / L, L / (0.1 * num_frames)))
    return errs


def kitti(gt, est, angle=angle):
    """The devkit's means over kitti_segments: all segments, and per length."""
    errs = kitti_segments(gt, est, angle)
    per = []
    for L in KITTI_LENGTHS:
        e = [x for x in errs if x[0] == L]
        per.append({"length_m": L, "segments": len(e),
                    "t_err_pct": 100 * sum(x[2] for x in e) / len(e),
                    "r_err_deg_per_100m": math.degrees(sum(x[1] for x in e) / len(e)) * 100})
    return {"segments": len(errs), "t_err_pct": 100 * sum(x[2] for x in errs) / len(errs),
            "r_err_deg_per_100m": math.degrees(sum(x[1] for x in errs) / len(errs)) * 100, "per_length": per}


def case(name, gt_path, est_path, gt_read, est_read, assoc="nearest", max_dt=0.01, method="se3", first=-1,
         delta=1, unit="f", all_pairs=False, with_kitti=False, extra_args=(), kitti_text=False):
    ts_g, P_g = gt_read
    ts_e, P_e = est_read
    if ts_g is None and ts_e is None:
        gt, est, st = P_g, P_e, None
    elif assoc == "interpolate":
        m = associate_interpolate(ts_g, P_g, ts_e, max_dt)
        gt = [g for g, _ in m]
        est = [P_e[j] for _, j in m]
        st = [ts_e[j] for _, j in m]
    else:
        pairs = (associate_greedy if assoc == "greedy" else associate_nearest)(ts_g, ts_e, max_dt)
        gt = [P_g[i] for i, _ in pairs]
        est = [P_e[j] for _, j in pairs]
        st = [ts_e[j] for _, j in pairs]
    est_aligned, scale = align(gt, est, method, first)
    at, ar = ape(gt, est_aligned)
    pairs = rpe_pairs(est_aligned, st, delta, unit, all_pairs)
    rt, rr = rpe(gt, est_aligned, pairs)
    args = ["--gt", gt_path, "--est", est_path, "--associate", assoc, "--max-dt", str(max_dt), "--align", method,
            "--rpe-delta", str(delta), "--rpe-unit", unit] + list(extra_args)
    if first > 0:
        args += ["--align-first", str(first)]
    if all_pairs:
        args.append("--all-pairs")
    expect = {"pairs": len(gt), "alignment": {"scale": scale}, "ape": {"trans": at, "rot_deg": ar},
              "rpe": {"trans": rt, "rot_deg": rr}}
    # The same rotation metrics with evo's and the devkit's acos of the trace (the pairs as above).
    evo = {"ape": {"rot_deg": ape(gt, est_aligned, evo_angle)[1]},
           "rpe": {"rot_deg": rpe(gt, est_aligned, pairs, evo_angle)[1]}}
    if with_kitti:
        args.append("--kitti")
        expect["kitti"] = kitti(gt, est_aligned)
        k = kitti(gt, est_aligned, evo_angle)
        evo["kitti"] = {"r_err_deg_per_100m": k["r_err_deg_per_100m"]}
    # evo's values equal ours on rotations from quaternions; on KITTI text matrices (orthonormal to 1e-6)
    # acos of the trace is off by (rounding of the trace) / sin(angle), e.g. +12 % on RPE rotation.
    return {"name": name, "args": args, "expect": expect, "evo_rotation": evo, "evo_rotation_equal": not kitti_text}


def main():
    fr2 = "tum/rgbd_dataset_freiburg2_desk/groundtruth.txt"
    fr1 = "tum/rgbd_dataset_freiburg1_xyz/groundtruth.txt"
    k00 = "kitti/odometry/dataset/poses/00.txt"
    k00t = "kitti/odometry/dataset/sequences/00/times.txt"
    v102 = "euroc/V1_02_medium/mav0/state_groundtruth_estimate0/data.csv"
    g_fr2, g_fr1 = read_tum(fr2), read_tum(fr1)
    g_k00 = read_kitti(k00)
    orb = "estimates/fr2_desk_ORB.txt"
    mono = "estimates/fr2_desk_ORB_kf_mono.txt"
    rgbd = "estimates/freiburg1_xyz-rgbdslam.txt"
    drift = "estimates/freiburg1_xyz-rgbdslam_drift.txt"
    e_orb, e_mono, e_rgbd, e_drift = read_tum(orb), read_tum(mono), read_tum(rgbd), read_tum(drift)
    cases = [
        case("fr2 ORB se3 frames", fr2, orb, g_fr2, e_orb),
        case("fr2 ORB metres all pairs", fr2, orb, g_fr2, e_orb, delta=1, unit="m", all_pairs=True),
        case("fr2 ORB metres consecutive", fr2, orb, g_fr2, e_orb, delta=0.5, unit="m"),
        case("fr2 ORB 10 frames all pairs", fr2, orb, g_fr2, e_orb, delta=10, all_pairs=True),
        case("fr2 ORB 10 frames", fr2, orb, g_fr2, e_orb, delta=10),
        case("fr2 ORB seconds all pairs", fr2, orb, g_fr2, e_orb, delta=2, unit="s", all_pairs=True),
        case("fr2 ORB degrees", fr2, orb, g_fr2, e_orb, delta=5, unit="deg"),
        case("fr2 mono sim3", fr2, mono, g_fr2, e_mono, method="sim3"),
        case("fr2 mono scale", fr2, mono, g_fr2, e_mono, method="scale"),
        case("fr2 mono sim3 first 20", fr2, mono, g_fr2, e_mono, method="sim3", first=20),
        case("fr1 rgbdslam greedy 0.02", fr1, rgbd, g_fr1, e_rgbd, assoc="greedy", max_dt=0.02),
        case("fr1 rgbdslam interpolate", fr1, rgbd, g_fr1, e_rgbd, assoc="interpolate"),
        case("fr1 drift origin", fr1, drift, g_fr1, e_drift, method="origin"),
        case("fr1 drift none", fr1, drift, g_fr1, e_drift, method="none"),
        case("kitti 00 ORB", k00, "estimates/KITTI_00_ORB.txt", g_k00, read_kitti("estimates/KITTI_00_ORB.txt"),
             with_kitti=True, kitti_text=True),
        case("kitti 00 SPTAM with times", k00, "estimates/KITTI_00_SPTAM.txt", read_kitti(k00, k00t),
             read_kitti("estimates/KITTI_00_SPTAM.txt", k00t), with_kitti=True,
             extra_args=["--gt-times", k00t, "--est-times", k00t], kitti_text=True),
        case("euroc V1_02 ns stamps", v102, "estimates/V102.txt", read_euroc(v102), read_tum("estimates/V102.txt")),
    ]
    bag = "bags/ROS_example.bag"
    cases.append(case("bag ORB-SLAM sim3", "bag:" + bag + ":groundtruth", "bag:" + bag + ":ORB-SLAM",
                      read_bag(bag, "groundtruth"), read_bag(bag, "ORB-SLAM"), method="sim3"))
    json.dump({"generator": "tests/eval/reference_metrics.py", "cases": cases}, sys.stdout, indent=1)
    sys.stdout.write("\n")


def one(gt, est):
    c = case("one", gt, est, read_tum(gt), read_tum(est))
    json.dump(c["expect"], sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    if ONE:
        one(sys.argv[2], sys.argv[3])
    else:
        main()
