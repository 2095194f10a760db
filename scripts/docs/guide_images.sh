#!/bin/sh
# Re-renders the user guide's pictures with the app itself, each with the command the guide prints
# under it: the window (`lidarscope ... --screenshot`) and the offscreen renderer (`render`).
# Needs a build (BUILD, default build/release) and an X display (run under xvfb-run -a on a
# server). The pictures of the window clicked through by hand (legend filter, colour scale,
# frames, export dialog) and of the 20M-point cloud are not remade here.
set -eu
cd "$(dirname "$0")/../.."
build=${BUILD:-build/release}
app="$build/app/lidarscope"
cli="$build/app/lidarscope-cli"
out=docs/images
sample=samples/oakland_part3_am_excerpt.xyz_label_conf
shared=../shared/data
home=$(mktemp -d)  # a first start: default layout and settings, nothing remembered
trap 'rm -rf "$home"' EXIT
window() { HOME="$home" "$app" "$@"; }

window "$sample" --compute --screenshot "$out/app_classes.png"
window "$sample" --compute --view timing --screenshot "$out/app_timing.png"
window samples/room_scan1.pcd --view ndt-eval --screenshot "$out/app_ndt_eval.png"
window samples/room_scan1.pcd --compute --view ellipsoids --screenshot "$out/app_ellipsoids.png"
if [ -f "$shared/oakland/oakland_part3_am.xyz_label_conf" ]; then
  window "$shared/oakland/oakland_part3_am.xyz_label_conf" --view playback --playback-ms 600 \
    --screenshot "$out/app_playback.png"
fi
if [ -f "$shared/oakland/oakland_part3_an.xyz_label_conf" ]; then
  window "$shared/oakland/oakland_part3_an.xyz_label_conf" --compute --view objects --pick 10 \
    --color object_kind --screenshot "$out/app_objects.png"
fi
if [ -f "$shared/kitti_seq/0000000000.pcd" ]; then
  window "$shared/kitti_seq/0000000000.pcd" --compute --view objects --pick 6 \
    --screenshot "$out/app_objects_kitti.png"
fi
"$cli" render samples/room_scan1.pcd --color elevation --width 960 --height 600 \
  --out "$out/render_room_elevation.png"
"$cli" render samples/room_scan1.pcd --color planarity --camera top --edl --width 960 --height 600 \
  --out "$out/render_room_planarity.png"
"$cli" render "$sample" --color label --camera top --point-size 3 --width 960 --height 600 \
  --out "$out/render_oakland_labels.png"
"$cli" render samples/room_scan1.pcd --ellipsoids octree --cell 0.25 --point-size 1 --width 960 \
  --height 600 \
  --out "$out/render_room_ndt.png"
echo "re-rendered the guide's pictures in $out"
