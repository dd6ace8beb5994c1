#!/usr/bin/env bash
# Writes the walkthrough pictures of docs/viewer.md (docs/images/walkthrough-*.png) with the
# demo model, as snapshots: the window draws the same. Look at them before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
gw=build/app/gwdebug
scene=scenes/builtin/highway_cut_in.gwscene.json
mkdir -p docs/images
"$gw" "$scene" --frame 20 --select 2 --snapshot docs/images/walkthrough-1-inspect.png
"$gw" "$scene" --frame 20 --select 2 --radius 30 --snapshot docs/images/walkthrough-2-radius.png
"$gw" "$scene" --frame 20 --select 2 --radius 30 --view chase --flow-t 0.5 \
  --snapshot docs/images/walkthrough-3-chase-flow.png
