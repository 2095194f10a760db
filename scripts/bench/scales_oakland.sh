#!/usr/bin/env bash
# Variable against fixed scale on the Oakland blocks (issue 6): train on block an, score the other
# six. Baselines: per-point balls at fixed radii (the seed compares with its best fixed scale) and
# the bundled voxel-support model; the variable-scale model uses Mitra with dampening.
# Usage: scripts/bench/scales_oakland.sh [NOISE] [FIXED_RADII]
# MITRA_FLAGS adds train flags for the variable-scale model (e.g. MITRA_FLAGS=--refine).
set -euo pipefail
noise=${1:-0.05}
radii=${2:-0.3 0.4 0.6}
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
data=${LIDARSCOPE_SHARED_DATA:-$here/../shared/data}/oakland
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cli" train "$data/oakland_part3_an.xyz_label_conf" --map "$data/classes.csv" --scales mitra --noise "$noise" ${MITRA_FLAGS:-} \
  --out "$work/mitra.json" >/dev/null
for r in $radii; do
  "$cli" train "$data/oakland_part3_an.xyz_label_conf" --map "$data/classes.csv" --scales fixed-radius --radius "$r" \
    --out "$work/ball_$r.json" >/dev/null
done
echo "block,baseline,baseline_macro_f1,mitra_macro_f1,baseline_errors,fixed_fraction,new_errors_fraction"
for block in aj ak al am ao ap; do
  for r in $radii; do
    "$cli" eval "$data/oakland_part3_$block.xyz_label_conf" --map "$data/classes.csv" --model "$work/mitra.json" \
      --baseline "$work/ball_$r.json" --json |
      /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); b=d['baseline']
print(f\"$block,ball:$r,{b['macro_f1']:.3f},{d['macro_f1']:.3f},{b['baseline_wrong']},{b['fixed_fraction']:.3f},{b['broken_fraction']:.3f}\")"
  done
done
