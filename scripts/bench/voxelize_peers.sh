#!/usr/bin/env bash
# Voxelisation peers on one cloud, median of N runs each (default 5), 0.1 m voxels:
#   PCL's VoxelGrid filter (pcl_voxel_grid; per-voxel centroids) and Open3D's
#   voxel_down_sample (per-voxel mean), against lidarscope's bench_voxelize on the same points.
# Usage: scripts/bench/voxelize_peers.sh CLOUD.pcd [RUNS]
# Needs: apt-get install pcl-tools python3-open3d
set -euo pipefail
cloud=$1
runs=${2:-5}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
out=$(mktemp --suffix=.pcd)
for _ in $(seq "$runs"); do
  pcl_voxel_grid "$cloud" "$out" -leaf 0.1,0.1,0.1 2>&1 | sed -n 's/.*Computing \[done, \([0-9.]*\) ms.*/\1/p'
done | median | sed 's/^/pcl_voxel_grid_ms=/'
rm -f "$out"
/usr/bin/python3 - "$cloud" "$runs" <<'PY'
import sys, time, statistics, open3d as o3d
cloud = o3d.io.read_point_cloud(sys.argv[1])
times = []
for _ in range(int(sys.argv[2])):
    start = time.perf_counter()
    down = cloud.voxel_down_sample(0.1)
    times.append(1000 * (time.perf_counter() - start))
print(f"open3d_voxel_down_sample_ms={statistics.median(times):.1f} voxels={len(down.points)}")
PY
