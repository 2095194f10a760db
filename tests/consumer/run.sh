#!/usr/bin/env bash
# Installs the LidarScope build BUILD_DIR into a scratch prefix, builds tests/consumer against the
# installed package (find_package(LidarScope)), and runs it on the bundled room scan through the
# installed samples: prints the consumer's line; fails on any step.
#   tests/consumer/run.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d /tmp/lidarscope-consumer-XXXXXX)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$here" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/build" >/dev/null
"$scratch/build/count_surfaces" "$scratch/prefix/share/lidarscope/samples/room_scan1.pcd"
