#pragma once
// Parameters of the orb visual odometry, with their defaults (the table in orb.cpp states their ranges;
// slam-run --list shows them).
#include "algorithm/visual_rig.hpp"

#include <string>

namespace slamfuse::algorithms::orb {

using Mode = algorithm::VisualMode;

struct OrbConfig {
    Mode mode = Mode::Auto;
    // Features.
    int features = 1000;       // ORB keypoints a frame
    double scale_factor = 1.2; // between pyramid levels
    int levels = 8;
    int fast_threshold = 20;
    // Matching and pose.
    int match_distance = 60;   // Hamming distance accepted for a match (of 256 bits)
    double match_ratio = 0.85; // best / second best, for matching without a pose prior
    double search_radius = 15; // pixels around a map point's predicted projection
    double ransac_px = 3.0;    // PnP RANSAC inlier threshold at level 0
    int min_inliers = 20;      // fewer PnP inliers: tracking lost
    int reloc_inliers = 50;    // inliers needed to relocalise against a keyframe
    int reloc_candidates = 5;  // keyframes tried when relocalising: the best place-recognition scores
    // Keyframes and local map.
    double keyframe_ratio = 0.75; // new keyframe when tracked points < ratio * points of the reference
    int keyframe_interval = 30;   // frames; a keyframe at least this often
    int local_keyframes = 8;      // whose points form the local map tracked against
    // Depth.
    double max_depth = 30; // metres; RGB-D points farther are not mapped (far points hold the heading)
    double stereo_max_depth =
        120; // in baselines; stereo points farther are not mapped (far points hold the heading)
    double rgbd_baseline = 0.08; // metres; virtual baseline of the depth term in the bundle adjustment
    // Bundle adjustment.
    int ba_window = 5; // keyframes optimised (0 = no bundle adjustment)
    int ba_iterations = 10;
    // Monocular initialisation.
    int init_matches = 100; // matches needed between the two first frames
    // Median parallax needed: below about 3 degrees a short, shallow baseline can give the mirrored
    // motion (the bas-relief ambiguity), kept for the whole run (docs/orb-vs-orb-slam2.md, section 1).
    double init_parallax_deg = 3.0;
    double init_forward_parallax_deg = 1.0; // when the baseline is within 30 deg of the optical axis
    // New points of a keyframe triangulated against this many previous keyframes (ORB-SLAM2: against
    // its covisible keyframes); the previous one alone gives short baselines.
    int mono_triangulate_keyframes = 5;
};

} // namespace slamfuse::algorithms::orb
