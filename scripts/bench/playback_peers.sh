#!/usr/bin/env bash
# Live playback (issue 8): the seven Oakland part3 blocks concatenated in acquisition order,
# streamed at sensor rates through every update method; t50 / t90 of creation-to-class latency and
# the sustainable rate (points per second of compute). Then KITTI frame by frame: voxelize +
# features + classify per frame (classify --json), median over the frames.
# Usage: scripts/bench/playback_peers.sh
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
data=${LIDARSCOPE_SHARED_DATA:-$here/../shared/data}
all=$(mktemp --suffix=.xyz_label_conf); out=$(mktemp --suffix=.pcd)
trap 'rm -f "$all" "$out"' EXIT
cat "$data"/oakland/oakland_part3_a?.xyz_label_conf > "$all"
echo "method,rate,points,voxels,t50_ms,t90_ms,compute_s,sustainable_rate"
for method in incremental fast direct default optimized; do
  for rate in 100000 50000 0; do
    "$cli" playback "$all" --streaming "$method" --rate "$rate" --json |
      /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin)
print(f\"$method,$rate,{d['points']},{d['voxels']},{d['t50_ms']:.1f},{d['t90_ms']:.1f},{d['compute_s']:.3f},{d['sustainable_rate']:.0f}\")"
  done
done
for frame in "$data"/kitti_seq/00000000[0-1]?.pcd; do
  "$cli" classify "$frame" "$out" --json | /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["features_s"] + d["classify_s"])'
done | sort -g | awk '{a[NR]=$1} END {print "kitti_frame_features_plus_classify_s_median=" a[int((NR+1)/2)] " frames=" NR}'
