#!/usr/bin/env bash
# Classification on the Oakland part3 blocks: train on part3_an, score every other block, per block,
# lidarscope (bundled-model settings, maximum likelihood and MAP) beside the Open3D + scikit-learn
# peer (../shared/peers/classify_open3d_gmm.py), same run. Prints one line per block and classifier.
# Usage: scripts/bench/classify_peers.sh [RADIUS]
# Needs: apt-get install python3-open3d python3-sklearn
set -euo pipefail
radius=${1:-0.4}
here=$(cd "$(dirname "$0")/../.." && pwd)
data=${LIDARSCOPE_SHARED_DATA:-$here/../shared/data}/oakland
peers=${LIDARSCOPE_PEERS:-$here/../shared/peers}
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
model=$(mktemp --suffix=.json)
trap 'rm -f "$model"' EXIT
"$cli" train --radius "$radius" --map "$data/classes.csv" --out "$model" "$data/oakland_part3_an.xyz_label_conf" >/dev/null
score() {  # macro-F1 and linear F1 from eval --json
  /usr/bin/python3 -c 'import json, sys
d = json.load(sys.stdin)
print("macro_f1=%.3f linear_f1=%.3f accuracy=%.3f" % (d["macro_f1"], d["per_class"]["linear"]["f1"], d["accuracy"]))'
}
for block in aj ak al am ao ap; do
  test_file="$data/oakland_part3_$block.xyz_label_conf"
  echo "$block lidarscope_ml $("$cli" eval --model "$model" --decision ml --map "$data/classes.csv" "$test_file" --json | score)"
  echo "$block lidarscope_map $("$cli" eval --model "$model" --decision map --map "$data/classes.csv" "$test_file" --json | score)"
  /usr/bin/python3 "$peers/classify_open3d_gmm.py" "$radius" "$data/oakland_part3_an.xyz_label_conf" "$test_file" |
    awk -v b="$block" '/^linear:/ {split($4, f, "="); lin=f[2]} /macroF1/ {for (i=1;i<=NF;i++) {split($i, kv, "="); v[kv[1]]=kv[2]}} END {printf "%s open3d_sklearn macro_f1=%s linear_f1=%s accuracy=%s\n", b, v["macroF1"], lin, v["accuracy"]}'
done
