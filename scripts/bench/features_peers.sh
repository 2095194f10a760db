#!/usr/bin/env bash
# Per-point (or per-voxel) covariance + eigen features at one radius: lidarscope against the peers in
# ../shared/peers, same cloud, same run, median of N runs each (default 3).
#   lidarscope: `features --json` (cold, one-shot process: voxelize + support + eigen = compute_s)
#   Open3D estimate_covariances + eigvalsh (2 threads), PCL pcl_normal_estimation (1 thread),
#   CloudCompare -FEATURE PLANARITY (its own total, load included).
# Usage: scripts/bench/features_peers.sh CLOUD.pcd CLOUD.xyz RADIUS [RUNS]
# Needs: apt-get install pcl-tools python3-open3d cloudcompare
set -euo pipefail
pcd=$1
text=$2
radius=$3
runs=${4:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
peers=${LIDARSCOPE_PEERS:-$here/../shared/peers}
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
out=$(mktemp --suffix=.pcd)
trap 'rm -f "$out"' EXIT

for _ in $(seq "$runs"); do
  "$cli" features "$pcd" "$out" --radius "$radius" --json |
    /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["compute_s"])'
done | median | sed 's/^/lidarscope_compute_s=/'
for _ in $(seq "$runs"); do
  /usr/bin/python3 "$peers/features_open3d.py" "$pcd" "$radius" | sed -n 's/.*features_s=\([0-9.]*\).*/\1/p'
done | median | sed 's/^/open3d_s=/'
for _ in $(seq "$runs"); do
  sh "$peers/features_pcl.sh" "$pcd" "$radius" | sed -n 's/.*Computed normals in \([0-9.]*\) ms.*/\1/p' |
    awk '{print $1 / 1000}'
done | median | sed 's/^/pcl_s=/'
for _ in $(seq "$runs"); do
  sh "$peers/features_cloudcompare.sh" "$text" "$radius" | sed -n 's/.*finished in \([0-9.]*\) s.*/\1/p'
done | median | sed 's/^/cloudcompare_s=/'
