#!/usr/bin/env bash
# Two lidarscope-cli binaries on the same clouds, interleaved (A, B, A, B, ...), ROUNDS rounds:
# the pipeline (features, classify), the support search alone and a playback at full speed, each
# a cold one-shot process. One CSV row per run; medians are the reader's (issue 24: no figure may
# regress across a refactoring).
#   scripts/bench/compare_binaries.sh OLD_CLI NEW_CLI [ROUNDS] > compare.csv
set -euo pipefail
old=$1; new=$2; rounds=${3:-5}
here=$(cd "$(dirname "$0")/../.." && pwd)
data=${LIDARSCOPE_SHARED_DATA:-$here/../shared/data}
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cat "$data"/oakland/oakland_part3_*.xyz_label_conf > "$dir/oakland_all.xyz_label_conf"
"$new" convert "$dir/oakland_all.xyz_label_conf" "$dir/oakland_all.pcd" >/dev/null
block="$data/oakland/oakland_part3_am.xyz_label_conf"
echo "round,binary,run,metric,seconds"
row() {  # round binary run json metric...
  local round=$1 binary=$2 run=$3 json=$4; shift 4
  /usr/bin/python3 - "$round" "$binary" "$run" "$json" "$@" <<'PY'
import json, sys
round_, binary, run, text, *metrics = sys.argv[1:]
j = json.loads(text)
for m in metrics:
    v = j
    for part in m.split("."):
        v = v[part]
    print(f"{round_},{binary},{run},{m},{v}")
PY
}
for round in $(seq "$rounds"); do
  for side in old new; do
    cli=${!side}
    row "$round" "$side" features "$("$cli" features "$dir/oakland_all.pcd" "$dir/f.pcd" --json)" \
      total_s compute_s voxelize_s support_s features_s
    row "$round" "$side" classify "$("$cli" classify "$dir/oakland_all.pcd" "$dir/c.pcd" --json)" \
      total_s features_s classify_s
    row "$round" "$side" playback "$("$cli" playback "$block" --rate 0 --json)" compute_s t90_ms
  done
done
