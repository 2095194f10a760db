#!/usr/bin/env bash
# The window's own frame times on a big cloud: `lidarscope CLOUD --orbit-frames 10` at point
# budgets of 1M and 3M, RUNS runs each (medians), 1280 x 800 on a virtual display, the default
# settings otherwise.
#   scripts/bench/window_frames.sh CLOUD [RUNS] [BUILD_DIR]
# Prints per budget: points drawn, ms per orbit frame (drawn in the widget and shown), ms per
# refinement at rest, seconds from opening to the first frame and to the first frame by view.
set -euo pipefail
cloud=$1
runs=${2:-3}
build=${3:-build/release}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for budget in 1000000 3000000; do
  for run in $(seq "$runs"); do
    mkdir -p "$out/config"
    XDG_CONFIG_HOME=$out/config LIDARSCOPE_NO_DIALOGS=1 \
      xvfb-run -a -s "-screen 0 1600x1000x24" "$build/app/lidarscope" "$cloud" \
      --point-budget "$budget" --orbit-frames 10 --size 1280x800 2>/dev/null |
      grep '^{' > "$out/${budget}_${run}.json"
    rm -rf "$out/config"
  done
done
python3 - "$out" <<'PY'
import json, pathlib, statistics, sys
runs = {}
for path in sorted(pathlib.Path(sys.argv[1]).glob("*.json")):
    budget, _ = path.stem.split("_")
    runs.setdefault(int(budget), []).append(json.loads(path.read_text()))
print("budget drawn frame_ms refine_ms first_frame_s refined_frame_s")
for budget, results in sorted(runs.items()):
    med = lambda key: statistics.median(r[key] for r in results)
    print(f"{budget} {results[0]['drawn_points']} {med('frame_ms'):.0f} {med('refine_ms'):.0f} "
          f"{med('first_frame_s'):.2f} {med('refined_frame_s'):.2f}")
PY
