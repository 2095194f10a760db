#!/usr/bin/env bash
# The window's memory on a cloud: opens it, computes features and classes, saves a screenshot and
# exits, on a virtual display, with the default settings. Prints the resident memory after Compute (the last sample before
# exit) and the peak (VmHWM), in MB and bytes per point.
#   scripts/bench/window_memory.sh CLOUD [BUILD_DIR]
set -euo pipefail
cloud=$1
build=${2:-build/release}
points=$("$build/app/lidarscope-cli" info "$cloud" | awk '$1 == "points" {print $2}')
display=:$((90 + RANDOM % 9))
Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
sleep 1
shot=$(mktemp --suffix=.png)
# A fresh settings folder: a point budget or radius remembered from an earlier session would
# change what is measured.
config=$(mktemp -d)
trap 'kill $xvfb 2>/dev/null || true; rm -rf "$config"' EXIT
DISPLAY=$display XDG_CONFIG_HOME=$config LIDARSCOPE_NO_DIALOGS=1 "$build/app/lidarscope" "$cloud" --compute \
  --screenshot "$shot" >/dev/null 2>&1 &
app=$!
rss=0
hwm=0
# The screenshot is saved once Compute has been applied: read the memory then, before the exit.
rm -f "$shot"
while kill -0 "$app" 2>/dev/null; do
  if [ -s "$shot" ] && [ "$rss" = 0 ]; then
    read -r rss hwm < <(awk '/VmRSS/ {r=$2} /VmHWM/ {h=$2} END {print r, h}' "/proc/$app/status")
  fi
  sleep 0.05
done
wait "$app"
rm -f "$shot"
awk -v r="$rss" -v h="$hwm" -v n="$points" 'BEGIN {
  printf "points %d\nafter compute %.0f MB (%.0f bytes per point)\npeak %.0f MB (%.0f bytes per point)\n",
         n, r / 1024, r * 1024 / n, h / 1024, h * 1024 / n }'
