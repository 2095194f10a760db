#!/usr/bin/env bash
# LAZ speed (issue 22) on the 20M-point cloud tiled from the Oakland blocks (tests/bench/bench_laz
# writes it as LAS point format 3 and 6 and as LAZ), ROUNDS rounds, one CSV row per measurement:
#   codec      the chunks alone, in memory (bench_laz): decode and encode, 1 and 2 threads
#   cli        lidarscope-cli end to end: convert LAS->LAZ, LAZ->LAS, LAS->LAS (the uncompressed
#              reference), read and write times from --json (each a cold one-shot process)
#   laz-perf   the native peer (../shared/peers/lazperf_rate.sh, one thread) when LAZPERF_SRC
#              names a laz-perf source tree
# Usage: [LAZPERF_SRC=DIR] scripts/bench/laz_rates.sh [ROUNDS] > laz_rates.csv
set -euo pipefail
rounds=${1:-5}
here=$(cd "$(dirname "$0")/../.." && pwd)
cli=${LIDARSCOPE_CLI:-$here/build/release/app/lidarscope-cli}
bench=${LIDARSCOPE_BENCH_LAZ:-$here/build/release/tests/bench/bench_laz}
peers=${LIDARSCOPE_PEERS:-$here/../shared/peers}
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
echo "round,kind,format,what,threads,points_per_s,seconds"
for round in $(seq "$rounds"); do
  LIDARSCOPE_LAZ_DIR="$dir" "$bench" --benchmark_format=json > "$dir/codec.json" 2>/dev/null
  /usr/bin/python3 - "$round" "$dir/codec.json" <<'PY'
import json, sys
round_, path = sys.argv[1:3]
for b in json.load(open(path))["benchmarks"]:
    what, fmt, threads = b["name"].split("/")[:3]
    print(f"{round_},codec,{fmt[-1]},{what},{threads},{b['points_per_s']:.0f},{b['real_time'] / 1000:.3f}")
PY
  for format in 3 6; do
    las="$dir/format$format.las"; laz="$dir/format$format.laz"
    points=$(/usr/bin/python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(375); print(struct.unpack_from('<Q',d,247)[0])" "$las")
    for step in "las laz encode" "laz las decode" "las las las"; do
      set -- $step
      out=$("$cli" convert "$dir/format$format.$1" "$dir/out.$2" --json)
      /usr/bin/python3 - "$round" "$format" "$3" "$points" "$out" <<'PY'
import json, sys
round_, fmt, what, points, out = sys.argv[1:6]
j = json.loads(out); points = int(points)
side = {"encode": "write_s", "decode": "read_s"}.get(what)
if side:
    print(f"{round_},cli,{fmt},{what},2,{points / j[side]:.0f},{j[side]:.3f}")
else:
    print(f"{round_},cli,{fmt},las_read,2,{points / j['read_s']:.0f},{j['read_s']:.3f}")
    print(f"{round_},cli,{fmt},las_write,2,{points / j['write_s']:.0f},{j['write_s']:.3f}")
PY
      rm -f "$dir/out.$2"
    done
    if [ -n "${LAZPERF_SRC:-}" ]; then
      "$peers/lazperf_rate.sh" "$LAZPERF_SRC" "$las" 1 > "$dir/peer.txt"
      /usr/bin/python3 - "$round" "$format" "$dir/peer.txt" <<'PY'
import re, sys
round_, fmt, path = sys.argv[1:4]
text = open(path).read()
for what in ("encode", "decode"):
    m = re.search(what + r"=([0-9.]+)M/s", text)
    if m:
        print(f"{round_},laz-perf,{fmt},{what},1,{float(m.group(1)) * 1e6:.0f},")
PY
    fi
  done
done
