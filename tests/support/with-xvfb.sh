#!/usr/bin/env bash
# Runs a command on a private Xvfb, for the render and window tests. The server is started with
# -displayfd: it takes a free display number itself and writes it only once it accepts
# connections, so there is no race for the number and none for readiness. It keeps Xvfb's
# default reset when the last client leaves (no -noreset), as xvfb-run does for users: the reset
# drops a client that connected meanwhile, which made VTK abort half the time after the display
# check had closed its connection ("bad X server connection", now fixed in ui/render/XDisplay.cpp;
# the render tests catch it coming back).
# Usage: tests/support/with-xvfb.sh COMMAND [ARGS...]
set -euo pipefail
dir=$(mktemp -d)
server=
cleanup() {
  if [ -n "$server" ]; then
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
mkfifo "$dir/display"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$dir/display" 2>"$dir/log" &
server=$!
if ! read -r -t 60 number < "$dir/display"; then
  echo "with-xvfb: Xvfb did not start:" >&2
  cat "$dir/log" >&2
  exit 1
fi
DISPLAY=":$number" "$@"
