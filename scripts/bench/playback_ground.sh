#!/usr/bin/env bash
# The seed's setting for its streaming result (reuse lowers t90 against direct): dense flat ground
# (1M points uniform on 60 x 40 m, z ~ N(0, 0.02 m), numpy seed 7) in push-broom order (the
# sensor advancing along x, 2,500 lines 2.4 cm apart, each swept along y), streamed at 100,000
# points/s in 1,000-point chunks through every update method. ROUNDS rounds, methods round-robin.
# Needs python3-numpy. Usage: scripts/bench/playback_ground.sh [ROUNDS] > playback_ground.csv
set -euo pipefail
rounds=${1:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
text=$(mktemp --suffix=.xyz); pcd=$(mktemp --suffix=.pcd)
trap 'rm -f "$text" "$pcd"' EXIT
/usr/bin/python3 - "$text" <<'PY'
import sys
import numpy as np
rng = np.random.default_rng(7)
n = 1_000_000
x, y, z = rng.uniform(0, 60, n), rng.uniform(0, 40, n), rng.normal(0, 0.02, n)
order = np.lexsort((y, np.floor(x / 0.024)))  # line by line along x, each line along y
np.savetxt(sys.argv[1], np.column_stack([x[order], y[order], z[order]]), fmt="%.4f")
PY
"$cli" convert "$text" "$pcd" > /dev/null
echo "round,method,t50_ms,t90_ms,compute_s,reads"
for round in $(seq "$rounds"); do
  for method in incremental fast direct default optimized; do
    axis=()
    [ "$method" = default ] && axis=(--axis y)  # the scan along the lines
    "$cli" playback "$pcd" --streaming "$method" "${axis[@]}" --rate 100000 --json |
      /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin)
print(f\"$round,$method,{d['t50_ms']:.1f},{d['t90_ms']:.1f},{d['compute_s']:.3f},{d['reads']}\")"
  done
done
