#!/usr/bin/env bash
# With SLAM_DATA pointing at nothing, a test case that needs a slice is skipped (77, as CTest counts it)
# with one line naming the folder and where the dataset comes from.
set -uo pipefail
code=0
err=$(SLAM_DATA=/nonexistent/slamfuse-data SLAMFUSE_CTEST=1 "$1" \
  --test-case='tum: fr3/teddy pairs as associate.py*' 2>&1 >/dev/null) || code=$?
want="skipped: needs /nonexistent/slamfuse-data/tum/rgbd_dataset_freiburg3_teddy (TUM RGB-D, https://cvg.cit.tum.de/data/datasets/rgbd-dataset/download; set SLAM_DATA, see README \"Data\")"
[ "$code" = 77 ] && [ "$err" = "$want" ] && { echo "ok    skipped with: $err"; exit 0; }
echo "FAIL  exit $code, stderr: $err"
exit 1
