#!/usr/bin/python3
"""Independent reference values for slam-eval's evo / KITTI devkit / rpg_trajectory_evaluation options
(Python 3 + numpy, nothing of slamfuse), written from the reference tools' own code:

- evo: --t_offset (sync.associate_trajectories: the offset is added to the estimate's stamps for the
  matching only), --t_start/--t_end (PoseTrajectory3D.reduce_to_time_range on the reference: absolute
  stamps, inclusive), --project_to_plane (PosePath3D.project after the alignment, before the metric);
- rpg_trajectory_evaluation: align_utils.alignTrajectory(method='posyaw') and
  compute_trajectory_errors.compute_relative_error with trajectory_utils.compute_comparison_indices_length,
  loop for loop, except that each start keeps its own end (rpg enumerates the list of found ends, which
  pairs later starts with the wrong ends after a gap; `--rpg-enumerate` prints what rpg's pairing gives on
  fr2/desk ORB-SLAM2, the figures in docs/metrics.md);
- the KITTI devkit (evaluate_odometry.cpp): calcSequenceErrors with the segment speed, saveErrorPlots'
  speed bins, and the summary over several sequences (saveStats on total_err: every segment of every
  sequence).

Association, Umeyama alignment, APE and RPE come from reference_metrics.py (evo's definitions). Run by
tests/eval/reference_test.cpp ("options match the independent reference script"):

    /usr/bin/python3 tests/eval/reference_options.py SLAM_DATA TMPDIR > cases.json
    /usr/bin/python3 tests/eval/reference_options.py SLAM_DATA TMPDIR --rpg-enumerate

TMPDIR receives the first 2000 poses of KITTI 00 (ground truth and ORB estimate), a second, shorter
sequence for the multi-sequence case. Every path in the output is absolute.
"""
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_metrics as rm  # noqa: E402

DATA = sys.argv[1]
TMP = sys.argv[2]
rm.DATA = DATA

_EPS = np.finfo(float).eps * 4.0
_NEXT_AXIS = [1, 2, 0, 1]
_AXES2TUPLE = {"sxyz": (0, 0, 0, 0), "rzyx": (0, 0, 0, 1)}


def euler_from_matrix(matrix, axes):
    """transformations.py (Gohlke), as vendored by evo and rpg, for the two sequences they use."""
    firstaxis, parity, repetition, frame = _AXES2TUPLE[axes]
    i = firstaxis
    j = _NEXT_AXIS[i + parity]
    k = _NEXT_AXIS[i - parity + 1]
    M = np.array(matrix, dtype=np.float64)[:3, :3]
    assert not repetition
    cy = math.sqrt(M[i, i] * M[i, i] + M[j, i] * M[j, i])
    if cy > _EPS:
        ax = math.atan2(M[k, j], M[k, k])
        ay = math.atan2(-M[k, i], cy)
        az = math.atan2(M[j, i], M[i, i])
    else:
        ax = math.atan2(-M[j, k], M[j, j])
        ay = math.atan2(-M[k, i], cy)
        az = 0.0
    if parity:
        ax, ay, az = -ax, -ay, -az
    if frame:
        ax, az = az, ax
    return ax, ay, az


def so3_exp(rotation_vector):
    """Rodrigues: the rotation by |v| about v / |v| (evo lie.so3_exp)."""
    theta = np.linalg.norm(rotation_vector)
    if theta == 0:
        return np.eye(3)
    a = rotation_vector / theta
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K


def project(poses, plane):
    """evo PosePath3D.project."""
    null_dim = {"xy": 2, "xz": 1, "yz": 0}[plane]
    out = []
    for P in poses:
        pose = P.copy()
        rotation_axis = np.zeros(3)
        rotation_axis[null_dim] = 1
        pose[null_dim, 3] = 0
        angle_axis = rotation_axis * euler_from_matrix(pose[:3, :3], "sxyz")[null_dim]
        pose[:3, :3] = so3_exp(angle_axis)
        out.append(pose)
    return out


def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def get_best_yaw(C):
    """rpg align_trajectory.get_best_yaw: maximize trace(Rz(theta) * C)."""
    A = C[0, 1] - C[1, 0]
    B = C[0, 0] + C[1, 1]
    return np.pi / 2 - np.arctan2(B, A)


def align_posyaw(gt, est, n_aligned):
    """rpg align_utils.alignPositionYaw (p_gt ~ R p_es + t): returns R, t."""
    p_es = np.array([P[:3, 3] for P in est])
    p_gt = np.array([P[:3, 3] for P in gt])
    if n_aligned == 1:
        C_R = np.dot(est[0][:3, :3], gt[0][:3, :3].transpose())
        R = rot_z(get_best_yaw(C_R))
        return R, p_gt[0] - np.dot(R, p_es[0])
    idxs = np.arange(0, p_es.shape[0]) if n_aligned == -1 else np.arange(0, n_aligned)
    model, data = p_gt[idxs], p_es[idxs]  # align_umeyama(gt_pos, est_pos, known_scale=True, yaw_only=True)
    mu_M, mu_D = model.mean(0), data.mean(0)
    rot_C = np.dot((data - mu_D).transpose(), model - mu_M)
    R = rot_z(get_best_yaw(rot_C))
    return R, mu_M - np.dot(R, mu_D)


def kitti_summary(err):
    """Means over all segments (saveStats), per length and per speed bin (saveErrorPlots)."""
    def pct(e):
        return 100 * sum(x[2] for x in e) / len(e)

    def deg(e):
        return math.degrees(sum(x[1] for x in e) / len(e)) * 100

    per_length = []
    for L in rm.KITTI_LENGTHS:
        e = [x for x in err if x[0] == L]
        per_length.append({"length_m": L, "segments": len(e), "t_err_pct": pct(e) if e else None,
                           "r_err_deg_per_100m": deg(e) if e else None})
    per_speed = []
    speed = 2
    while speed < 25:
        e = [x for x in err if abs(x[3] - speed) < 2.0]
        keep = len(e) > 2.5  # "we require at least 3 values"
        per_speed.append({"speed_mps": speed, "segments": len(e), "t_err_pct": pct(e) if keep else None,
                          "r_err_deg_per_100m": deg(e) if keep else None})
        speed += 2
    return {"segments": len(err), "t_err_pct": pct(err), "r_err_deg_per_100m": deg(err),
            "per_length": per_length, "per_speed": per_speed}


def get_distance_from_start(gt_translation):
    distances = np.diff(gt_translation[:, 0:3], axis=0)
    distances = np.sqrt(np.sum(np.multiply(distances, distances), 1))
    distances = np.cumsum(distances)
    return np.concatenate(([0], distances))


def compute_comparison_indices_length(distances, dist, max_dist_diff):
    """rpg trajectory_utils: for each start, the loop's first strict minimum of |d_i - (d + dist)| below
    max_dist_diff, found with numpy's argmin (the first of equal minima, as the loop's strict '<').
    Returns (start, end) pairs; rpg returns the ends alone (see compute_relative_error)."""
    pairs = []
    for idx, d in enumerate(distances):
        diffs = np.abs(distances[idx:] - (d + dist))
        k = int(np.argmin(diffs))
        if diffs[k] < max_dist_diff:
            pairs.append((idx, idx + k))
    return pairs


def compute_relative_error(p_es, p_gt, dist, max_dist_diff, accum_distances, scale, rpg_enumerate=False):
    """rpg compute_trajectory_errors.compute_relative_error with T_cm = I; p_es, p_gt are 4x4 poses.

    rpg loops `for idx, c in enumerate(comparisons)` over the list of found ends, so after a start without
    an end (a gap in the ground truth) its idx is no longer the start of c. slam-eval keeps each start with
    its own end (docs/metrics.md); rpg_enumerate=True gives rpg's pairing, for the figures in the docs."""
    pairs = compute_comparison_indices_length(accum_distances, dist, max_dist_diff)
    if rpg_enumerate:
        pairs = list(enumerate(c for _, c in pairs))
    if len(pairs) < 2:
        return [], 0
    errors = []
    for idx, c in pairs:
        T_c1, T_c2 = p_es[idx], p_es[c]
        T_c1_c2 = np.dot(np.linalg.inv(T_c1), T_c2)
        T_c1_c2[:3, 3] *= scale
        T_m1_m2 = np.dot(np.linalg.inv(p_gt[idx]), p_gt[c])
        T_error_in_c2 = np.dot(np.linalg.inv(T_m1_m2), T_c1_c2)
        T_c2_rot = np.eye(4)
        T_c2_rot[0:3, 0:3] = T_c2[0:3, 0:3]
        errors.append(np.dot(T_c2_rot, np.dot(T_error_in_c2, np.linalg.inv(T_c2_rot))))
    out = {"trans": [], "trans_pct": [], "rot_deg": [], "yaw_deg": [], "gravity_deg": [], "rot_deg_per_m": []}
    for e in errors:
        tn = np.linalg.norm(e[0:3, 3])
        ypr = euler_from_matrix(e, "rzyx")
        out["trans"].append(tn)
        out["trans_pct"].append(tn / dist * 100)
        out["rot_deg"].append(math.degrees(rm.angle(e[:3, :3])))  # rpg: acos of the trace, see docs
        out["yaw_deg"].append(abs(ypr[0]) * 180.0 / np.pi)
        out["gravity_deg"].append(np.sqrt(ypr[1] ** 2 + ypr[2] ** 2) * 180.0 / np.pi)
        out["rot_deg_per_m"].append(out["rot_deg"][-1] / dist)
    return out, len(errors)


def evaluate(gt_read, est_read, t_offset=None, t_start=None, t_end=None, method="se3", first=-1, plane=None,
             delta=1, unit="f", with_kitti=False, subtraj=None):
    """evo_ape/evo_rpe's order: window on the reference, associate (with the offset), align, project,
    metrics. Returns the expected JSON values and the KITTI segments."""
    ts_g, P_g = gt_read
    ts_e, P_e = est_read
    if t_start is not None or t_end is not None:  # reduce_to_time_range on the reference
        lo = rm.ns(t_start) if t_start is not None else ts_g[0]
        hi = rm.ns(t_end) if t_end is not None else ts_g[-1]
        ids = np.where(np.logical_and(ts_g >= lo, ts_g <= hi))[0]
        ts_g, P_g = ts_g[ids], [P_g[i] for i in ids]
    if ts_g is None and ts_e is None:
        gt, est, st = list(P_g), list(P_e), None
    else:
        shifted = ts_e + (rm.ns(t_offset) if t_offset is not None else 0)
        pairs = rm.associate_nearest(ts_g, shifted, 0.01)
        gt = [P_g[i] for i, _ in pairs]
        est = [P_e[j] for _, j in pairs]
        st = [ts_e[j] for _, j in pairs]
    if method == "posyaw":
        R, t = align_posyaw(gt, est, first)
        aligned = []
        for P in est:
            Q = np.eye(4)
            Q[:3, :3] = R @ P[:3, :3]
            Q[:3, 3] = R @ P[:3, 3] + t
            aligned.append(Q)
        scale = 1.0
    else:
        aligned, scale = rm.align(gt, est, method, first)
    gt_m, est_m = (project(gt, plane), project(aligned, plane)) if plane else (gt, aligned)
    at, ar = rm.ape(gt_m, est_m)
    rp = rm.rpe_pairs(est_m, st, delta, unit, False)
    rt, rr = rm.rpe(gt_m, est_m, rp)
    expect = {"pairs": len(gt), "alignment": {"scale": scale}, "ape": {"trans": at, "rot_deg": ar},
              "rpe": {"trans": rt, "rot_deg": rr}}
    segments = rm.kitti_segments(gt_m, est_m) if with_kitti else []
    if with_kitti:
        expect["kitti"] = kitti_summary(segments)
    if subtraj is not None:
        # rpg: the boxplot distances are percentages of the raw ground truth's length (in the time range),
        # truncated to 2 decimals; relative errors on the matched poses as estimated, with the scale.
        traj_length = get_distance_from_start(np.array([P[:3, 3] for P in P_g]))[-1]
        if subtraj[0] == "pct":
            lengths = [math.trunc(p * traj_length * 100.0) / 100.0 for p in subtraj[1]]
        else:
            lengths = subtraj[1]
        accum = get_distance_from_start(np.array([P[:3, 3] for P in gt]))
        out = []
        for L in lengths:
            errs, n = compute_relative_error(est, gt, L, 0.2 * L, accum, scale)
            one = {"length_m": L, "pairs": n}
            if n:
                one.update({k: rm.stats(v) for k, v in errs.items()})
            out.append(one)
        expect["subtrajectory"] = {"path_length_m": float(traj_length), "scale": scale, "lengths": out}
    return expect, segments


def head(src, n, name):
    """The first n data lines of a file into TMP (a shorter sequence for the multi-sequence case)."""
    path = os.path.join(TMP, name)
    with open(os.path.join(DATA, src)) as f, open(path, "w") as out:
        out.writelines(f.readlines()[:n])
    return path


def main():
    d = lambda p: os.path.join(DATA, p)  # noqa: E731
    fr2, fr1 = d("tum/rgbd_dataset_freiburg2_desk/groundtruth.txt"), d("tum/rgbd_dataset_freiburg1_xyz/groundtruth.txt")
    orb, mono, rgbd = d("estimates/fr2_desk_ORB.txt"), d("estimates/fr2_desk_ORB_kf_mono.txt"), d(
        "estimates/freiburg1_xyz-rgbdslam.txt")
    v102, v102_est = d("euroc/V1_02_medium/mav0/state_groundtruth_estimate0/data.csv"), d("estimates/V102.txt")
    k00, k00_orb, k00_sptam = d("kitti/odometry/dataset/poses/00.txt"), d("estimates/KITTI_00_ORB.txt"), d(
        "estimates/KITTI_00_SPTAM.txt")
    g_fr2, g_fr1, e_orb = rm.read_tum(fr2), rm.read_tum(fr1), rm.read_tum(orb)
    cases = []

    def case(name, args, gt_read, est_read, **kw):
        expect, _ = evaluate(gt_read, est_read, **kw)
        cases.append({"name": name, "args": args, "expect": expect})

    base = lambda g, e: ["--gt", g, "--est", e, "--associate", "nearest", "--max-dt", "0.01"]  # noqa: E731
    case("fr2 ORB t-offset +0.5", base(fr2, orb) + ["--t-offset", "0.5"], g_fr2, e_orb, t_offset="0.5")
    case("fr2 ORB t-offset -0.25", base(fr2, orb) + ["--t-offset", "-0.25"], g_fr2, e_orb, t_offset="-0.25")
    case("fr2 ORB window", base(fr2, orb) + ["--t-start", "1311868170.0", "--t-end", "1311868190.5"], g_fr2,
         e_orb, t_start="1311868170.0", t_end="1311868190.5")
    case("fr2 ORB window from", base(fr2, orb) + ["--t-start", "1311868200"], g_fr2, e_orb, t_start="1311868200")
    case("fr2 ORB xy plane", base(fr2, orb) + ["--project-to-plane", "xy"], g_fr2, e_orb, plane="xy")
    case("fr2 ORB yz plane 10 frames", base(fr2, orb) + ["--project-to-plane", "yz", "--rpe-delta", "10"], g_fr2,
         e_orb, plane="yz", delta=10)
    case("fr2 mono sim3 xz plane", base(fr2, mono) + ["--align", "sim3", "--project-to-plane", "xz"], g_fr2,
         rm.read_tum(mono), method="sim3", plane="xz")
    case("fr2 ORB posyaw", base(fr2, orb) + ["--align", "posyaw"], g_fr2, e_orb, method="posyaw")
    case("fr2 ORB posyaw first pose", base(fr2, orb) + ["--align", "posyaw", "--align-first", "1"], g_fr2, e_orb,
         method="posyaw", first=1)
    case("fr1 rgbdslam posyaw first 100", base(fr1, rgbd) + ["--align", "posyaw", "--align-first", "100"], g_fr1,
         rm.read_tum(rgbd), method="posyaw", first=100)
    case("euroc V1_02 posyaw xy window offset",
         base(v102, v102_est) + ["--align", "posyaw", "--project-to-plane", "xy", "--t-offset", "0.005",
                                 "--t-start", "1403715530", "--t-end", "1403715590"],
         rm.read_euroc(v102), rm.read_tum(v102_est), method="posyaw", plane="xy", t_offset="0.005",
         t_start="1403715530", t_end="1403715590")
    case("fr2 ORB subtraj", base(fr2, orb) + ["--subtraj"], g_fr2, e_orb,
         subtraj=("pct", [0.1, 0.2, 0.3, 0.4, 0.5]))
    case("fr2 mono sim3 subtraj metres", base(fr2, mono) + ["--align", "sim3", "--subtraj-lengths", "0.5,1,2"],
         g_fr2, rm.read_tum(mono), method="sim3", subtraj=("m", [0.5, 1.0, 2.0]))
    case("fr2 ORB window subtraj 25%", base(fr2, orb) + ["--t-end", "1311868190", "--subtraj-lengths", "25%"],
         g_fr2, e_orb, t_end="1311868190", subtraj=("pct", [0.25]))
    g_k00 = rm.read_kitti(k00)
    e1, s1 = evaluate(g_k00, rm.read_kitti(k00_orb), with_kitti=True)
    cases.append({"name": "kitti 00 ORB per speed", "args": ["--gt", k00, "--est", k00_orb, "--kitti"], "expect": e1})
    case("kitti 00 SPTAM subtraj", ["--gt", k00, "--est", k00_sptam, "--subtraj-lengths", "10%,30%"], g_k00,
         rm.read_kitti(k00_sptam), subtraj=("pct", [0.1, 0.3]))

    # Two sequences of different lengths: the devkit's average over every segment of both, which is not
    # the mean of the two sequences' means (the test checks that it differs).
    k_gt2, k_est2 = head(k00, 2000, "00_first2000.txt"), head(k00_sptam, 2000, "sptam_first2000.txt")
    e2, s2 = evaluate(rm.read_kitti(k_gt2), rm.read_kitti(k_est2), with_kitti=True)
    cases.append({"name": "kitti two sequences", "args": ["--gt", k00, "--est", k00_orb, "--gt", k_gt2, "--est",
                                                          k_est2, "--kitti"],
                  "expect": {"sequences": [{"pairs": e1["pairs"], "kitti": e1["kitti"]},
                                           {"pairs": e2["pairs"], "kitti": e2["kitti"]}],
                             "kitti": kitti_summary(s1 + s2)},
                  "mean_of_means_t_err_pct": (e1["kitti"]["t_err_pct"] + e2["kitti"]["t_err_pct"]) / 2})
    json.dump({"generator": "tests/eval/reference_options.py", "cases": cases}, sys.stdout, indent=1)
    sys.stdout.write("\n")


def rpg_enumerate_figures():
    """fr2/desk ORB-SLAM2 at 10 % of the path: the mean translation error with each start's own end and
    with rpg's enumerate() pairing."""
    gt_read, est_read = rm.read_tum(os.path.join(DATA, "tum/rgbd_dataset_freiburg2_desk/groundtruth.txt")), \
        rm.read_tum(os.path.join(DATA, "estimates/fr2_desk_ORB.txt"))
    pairs = rm.associate_nearest(gt_read[0], est_read[0], 0.01)
    gt = [gt_read[1][i] for i, _ in pairs]
    est = [est_read[1][j] for _, j in pairs]
    length = math.trunc(0.1 * get_distance_from_start(np.array([P[:3, 3] for P in gt_read[1]]))[-1] * 100.0) / 100.0
    accum = get_distance_from_start(np.array([P[:3, 3] for P in gt]))
    for rpg in (False, True):
        errs, n = compute_relative_error(est, gt, length, 0.2 * length, accum, 1.0, rpg_enumerate=rpg)
        print("rpg enumerate" if rpg else "own end", length, n, "trans mean", np.mean(errs["trans"]),
              "yaw mean", np.mean(errs["yaw_deg"]))


if __name__ == "__main__":
    if len(sys.argv) > 3 and sys.argv[3] == "--rpg-enumerate":
        rpg_enumerate_figures()
    else:
        main()
