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
# A real failure: nuScenes scene-0061 (imported from ../shared/data; never committed).
shared=${GW_SHARED_DATA:-../shared/data}
pkl=$shared/scenarionet/sd_nuscenes_v1.0-mini_scene-0061.pkl
if [ -f "$pkl" ]; then
  out=$(mktemp -d)
  "$gw" import "$pkl" -o "$out" --force > /dev/null
  nus=$out/nuscenes_scene-0061.gwscene.json
  "$gw" "$nus" --frame 26 --select 198 --snapshot docs/images/walkthrough-nuscenes-1-failure.png
  "$gw" "$nus" --frame 26 --select 198 --radius 16 --k 32 \
    --snapshot docs/images/walkthrough-nuscenes-2-seen.png
  # The driving score (docs/driving-score.md) of frame 20: why PDMS is 0.
  score_panels=timeline,scene,parameters,driving_score,kinematics
  "$gw" "$nus" --frame 20 --panels "$score_panels" --zoom 12 --score-focus nc \
    --snapshot docs/images/walkthrough-nuscenes-3-score.png
  "$gw" "$nus" --frame 20 --panels "$score_panels" --zoom 12 --score-focus ep \
    --kinematics tracked --snapshot docs/images/walkthrough-nuscenes-4-progress.png
  rm -rf "$out"
fi
