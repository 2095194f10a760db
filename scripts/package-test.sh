#!/usr/bin/env bash
# Builds the Debian packages of a LidarScope build (lidarscope, lidarscope-dev) and checks the
# program package as a user would get it: its dependencies resolve on this Debian (apt-get
# --simulate), its files unpack into a scratch root, and the unpacked lidarscope-cli runs `info` on
# a bundled sample and `classify` with the bundled model, both found relative to the executable
# (nothing from the source tree).
#   scripts/package-test.sh [BUILD_DIR]     (default build/release; prints the .deb's path)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "${1:-build/release}" && pwd)
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls -t "$build"/lidarscope_*.deb | head -1)
ls "$build"/lidarscope-dev_*.deb >/dev/null
root=$(mktemp -d /tmp/lidarscope-package-XXXXXX)
trap 'rm -rf "$root"' EXIT
dpkg-deb --field "$deb" Package Version Depends
sudo=(); [ "$(id -u)" -eq 0 ] || sudo=(sudo)
"${sudo[@]}" apt-get install --simulate -qq "$deb" >/dev/null
dpkg-deb -x "$deb" "$root"
test -f "$root/usr/share/doc/lidarscope/user-guide.md"
test -x "$root/usr/bin/lidarscope" -a -x "$root/usr/bin/lidarscope-render"
cli="$root/usr/bin/lidarscope-cli"
sample="$root/usr/share/lidarscope/samples/oakland_part3_am_excerpt.xyz_label_conf"
env -u LIDARSCOPE_RESOURCES "$cli" info "$sample" | grep -q "points"
env -u LIDARSCOPE_RESOURCES "$cli" classify "$sample" "$root/classes.las" --json \
  | grep -q "$root/usr/share/lidarscope/resources/models/oakland_geometric_forest.json"
echo "$deb: unpacked, info and classify ran with the packaged model"
