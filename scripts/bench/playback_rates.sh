#!/usr/bin/env bash
# Live playback (issue 8): per update method, the latency at the seed's 100,000 points/s (fixed
# 1,000-point chunks) and the highest sustainable rate (--find-rate: adaptive chunks, bounded
# latency), warm (the probes replay one engine, its buffers kept) and cold (--cold: a new engine per
# probe, every page first touched during the stream), on the seven Oakland part3 blocks
# concatenated in acquisition order. ROUNDS rounds, methods round-robin within each (this machine
# is noisy: take medians).
# Usage: scripts/bench/playback_rates.sh [ROUNDS] > playback_rates.csv
set -euo pipefail
rounds=${1:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
data=${LIDARSCOPE_SHARED_DATA:-$here/../shared/data}
all=$(mktemp --suffix=.xyz_label_conf); pcd=$(mktemp --suffix=.pcd)
trap 'rm -f "$all" "$pcd"' EXIT
cat "$data"/oakland/oakland_part3_a?.xyz_label_conf > "$all"
"$cli" convert "$all" "$pcd" > /dev/null
echo "round,method,t50_100k_ms,t90_100k_ms,compute_100k_s,sustainable_rate,t90_at_sustainable_ms,largest_chunk,sustainable_rate_cold"
for round in $(seq "$rounds"); do
  for method in incremental fast direct default optimized; do
    fixed=$("$cli" playback "$pcd" --streaming "$method" --rate 100000 --json)
    found=$("$cli" playback "$pcd" --streaming "$method" --find-rate --json)
    cold=$("$cli" playback "$pcd" --streaming "$method" --find-rate --cold --json)
    /usr/bin/python3 - "$round" "$method" "$fixed" "$found" "$cold" <<'PY'
import json, sys
round_, method = sys.argv[1], sys.argv[2]
fixed, found, cold = (json.loads(a) for a in sys.argv[3:6])
best = [p for p in found["probes"] if p["rate"] == found["sustainable_rate"]]
t90 = f"{best[0]['t90_ms']:.1f}" if best else ""
chunk = best[0]["largest_chunk"] if best else ""
print(f"{round_},{method},{fixed['t50_ms']:.1f},{fixed['t90_ms']:.1f},{fixed['compute_s']:.3f},"
      f"{found['sustainable_rate']:.0f},{t90},{chunk},{cold['sustainable_rate']:.0f}")
PY
  done
done
