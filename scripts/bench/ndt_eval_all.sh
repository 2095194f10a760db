#!/usr/bin/env bash
# The ICRA 2011 evaluation on the single-position scans of ../shared/data (issue 7): KITTI frame 0,
# the PCL room scan, OctoMap's scan.xyz (sensor at the origin in each), cells 0.25 0.5 1 2 m (the
# octree levels below 4 m roots), 10 folds. Writes OUT/NAME/{roc,accuracy,precision}.csv and
# OUT/NAME.json, and plots OUT/NAME.png. Also the cold one-shot `ndt` build per cell size (median of 3).
# Usage: scripts/bench/ndt_eval_all.sh OUT
set -euo pipefail
out=$1
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
data=${LIDARSCOPE_SHARED_DATA:-$here/../shared/data}
mkdir -p "$out"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
for entry in kitti:kitti_seq/0000000000.pcd room:pcl_tutorials/room_scan1.pcd octomap_scan:octomap/scan.xyz; do
  name=${entry%%:*}; file=$data/${entry#*:}
  "$cli" ndt-eval "$file" --origin 0,0,0 --cells 0.25,0.5,1,2 --folds 10 --out "$out/$name" --json > "$out/$name.json"
  /usr/bin/python3 "$here/scripts/bench/plot_ndt_eval.py" "$out/$name" "$out/$name.png" "$name: 10-fold ROC, accuracy, precision"
done
for cell in 0.25 0.5 1 2; do
  for _ in 1 2 3; do
    "$cli" ndt "$data/kitti_seq/0000000000.pcd" "$out/cells.csv" --cell "$cell" --json |
      /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["build_s"])'
  done | median | sed "s/^/kitti_ndt_grid_cold_build_s_cell_$cell=/"
done
