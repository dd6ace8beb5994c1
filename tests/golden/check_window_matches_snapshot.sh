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
timeout 120 xvfb-run -a -s "-screen 0 1920x1080x24" "$gwdebug" "$@" \
  --screenshot-and-exit "$out/window.png" || exit 1
"$gwdebug" "$@" --snapshot "$out/snapshot.png" --compare "$out/window.png"
