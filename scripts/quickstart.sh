#!/usr/bin/env bash
# LidarScope quick start on Debian 12.
#   scripts/quickstart.sh app    install what is missing, build, open the app on a bundled sample
#   scripts/quickstart.sh test   install what is missing, build (warnings as errors), run every test
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-app}

install_missing() {
  local wanted missing=()
  mapfile -t wanted < <(sed -e 's/#.*//' -e '/^\s*$/d' scripts/debian-packages.txt)
  for pkg in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return
  fi
  echo "Installing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # build PRESET
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$(nproc)"
}

install_missing
case "$mode" in
  app)
    build release
    sample=samples/oakland_part3_am_excerpt.xyz_label_conf
    build/release/app/lidarscope-cli info "$sample"
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      echo "Opening LidarScope on $sample"
      exec build/release/app/lidarscope "$sample" --compute
    fi
    # No display (a server, CI): run the same window on a virtual one and save what it shows.
    echo "No display: rendering the window on Xvfb to build/release/lidarscope-window.png"
    LIDARSCOPE_NO_DIALOGS=1 xvfb-run -a -s "-screen 0 1600x1000x24" \
      build/release/app/lidarscope "$sample" --compute --screenshot build/release/lidarscope-window.png
    ;;
  test)
    scripts/check-format.sh
    build strict
    ctest --preset strict -j "$(nproc)"
    scripts/package-test.sh build/strict
    scripts/fuzz.sh 20
    ;;
  *)
    echo "usage: $0 app|test" >&2
    exit 2
    ;;
esac
