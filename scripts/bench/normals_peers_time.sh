#!/usr/bin/env bash
# Normal estimation time on one real cloud: lidarscope scales (mitra, cold one-shot process) against
# Open3D estimate_normals (KNN 30, all cores) and CloudCompare -OCTREE_NORMALS AUTO (load included),
# median of RUNS. Usage: scripts/bench/normals_peers_time.sh CLOUD.xyz [RUNS]
set -euo pipefail
cloud=$1
runs=${2:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
plain=$(mktemp --suffix=.xyz); out=$(mktemp --suffix=.pcd); asc=$(mktemp --suffix=.asc)
trap 'rm -f "$plain" "$out" "$asc"' EXIT
grep -v '^#' "$cloud" | cut -d' ' -f1-3 > "$plain"
for _ in $(seq "$runs"); do
  "$cli" scales "$cloud" "$out" --select mitra --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["select_s"])'
done | median | sed 's/^/lidarscope_mitra_s=/'
for _ in $(seq "$runs"); do
  /usr/bin/python3 -c "
import sys, time, numpy as np, open3d as o3d
c = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.loadtxt('$plain')))
t = time.perf_counter(); c.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(30)); print(time.perf_counter() - t)"
done | median | sed 's/^/open3d_knn30_s=/'
for _ in $(seq "$runs"); do
  QT_QPA_PLATFORM=offscreen CloudCompare -SILENT -NO_TIMESTAMP -AUTO_SAVE OFF -O "$plain" -OCTREE_NORMALS AUTO \
    -C_EXPORT_FMT ASC -SAVE_CLOUDS FILE "$asc" 2>&1 | sed -n 's/.*finished in \([0-9.]*\) s.*/\1/p'
done | median | sed 's/^/cloudcompare_auto_s=/'
