#!/usr/bin/env bash
# Level of detail against every-n-th decimation on a big cloud: `render --frames` (orbit) at
# point budgets of 1M and 3M, RUNS runs each (medians), on a virtual display.
#   scripts/bench/render_detail.sh CLOUD [RUNS] [BUILD_DIR]
# Prints one line per budget and method: frame and refine milliseconds, seconds from the start
# to the first (every n-th) and to the refined frame, the hierarchy's build seconds and bytes.
set -euo pipefail
cloud=$1
runs=${2:-3}
build=${3:-build/release}
out=$(mktemp -d)
for budget in 1000000 3000000; do
  for detail in hierarchy every-nth; do
    for run in $(seq "$runs"); do
      xvfb-run -a -s "-screen 0 1600x1000x24" "$build/app/lidarscope-cli" render "$cloud" \
        --out "$out/frame.png" --frames 10 --point-budget "$budget" --detail "$detail" --json \
        2>/dev/null | sed -n '/^{/,/^}/p' > "$out/${budget}_${detail}_${run}.json"
    done
  done
done
python3 - "$out" <<'PY'
import json, pathlib, statistics, sys
runs = {}
for path in sorted(pathlib.Path(sys.argv[1]).glob("*.json")):
    budget, detail, _ = path.stem.split("_")
    runs.setdefault((budget, detail), []).append(json.loads(path.read_text()))
print("budget detail drawn frame_ms refine_ms first_frame_s refined_frame_s hierarchy_s hierarchy_MB")
for (budget, detail), results in sorted(runs.items()):
    med = lambda key: statistics.median(r[key] for r in results)
    print(f"{budget} {detail} {results[0]['drawn_points']} {med('frame_ms'):.0f} {med('refine_ms'):.0f} "
          f"{med('first_frame_s'):.2f} {med('refined_frame_s'):.2f} {med('hierarchy_s'):.2f} "
          f"{results[0]['hierarchy_bytes'] / 1e6:.0f}")
PY
rm -rf "$out"
