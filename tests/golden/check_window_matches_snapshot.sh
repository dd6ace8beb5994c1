#!/usr/bin/env bash
# The interactive window (GLFW under Xvfb) and the headless snapshot (EGL) must draw the same
# picture for the same options.
#   check_window_matches_snapshot.sh GWDEBUG OUT_DIR GWDEBUG_ARGS...
set -u
gwdebug=$1 out=$2
shift 2
mkdir -p "$out"
if ! command -v xvfb-run >/dev/null; then
  echo "error: xvfb-run is missing (tools/install-deps.sh installs xvfb)"
  exit 1
fi
# Its own display number (the window tests take 140 on): two xvfb-run -a at once can collide.
timeout 300 xvfb-run -n 139 -s "-screen 0 1920x1080x24 -noreset" "$gwdebug" "$@" \
  --screenshot-and-exit "$out/window.png" || exit 1
"$gwdebug" "$@" --snapshot "$out/snapshot.png" --compare "$out/window.png"
