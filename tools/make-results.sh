#!/usr/bin/env bash
# Regenerates the tables of docs/results.md (between its "tables" markers) and their CSVs in
# docs/results/: every module configuration with every seed (tools/train-demo.sh --all) on the
# held-out generated set, the built-in scenes and every real recording in ../shared/data (imported
# into build/real), as mean ± spread over seeds; the model's own statistics (plan selection,
# confidences, alpha, ECIG fallbacks); the neighbour-selection and flow-steps sweeps of the default
# model. Needs a Release build (build/app/gwdebug). About 10 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
gwdebug=build/app/gwdebug
runs=assets/models/runs
full=assets/models/graphworld-demo.safetensors
seeds=(7 8) variants=(full no_ecig no_wscp neither)
for v in "${variants[@]}"; do for s in "${seeds[@]}"; do
  [ -f "$runs/$v-s$s.safetensors" ] || { echo "error: $runs/$v-s$s.safetensors missing (tools/train-demo.sh --all)" >&2; exit 1; }
done; done
heldout_seed=900000 heldout_count=200
heldout=build/heldout-$heldout_seed-$heldout_count
if [ ! -f "$heldout/.complete" ]; then
  rm -rf "$heldout" && mkdir -p "$heldout"
  "$gwdebug" generate corpus -o "$heldout" --count "$heldout_count" --seed "$heldout_seed" > /dev/null
  touch "$heldout/.complete"
fi
shared=${GW_SHARED_DATA:-../shared/data}
real=build/real
rm -rf "$real" && mkdir -p "$real"
for f in "$shared"/scenarionet/*.pkl "$shared"/commonroad/*.xml; do
  [ -f "$f" ] && "$gwdebug" import "$f" -o "$real" --force > /dev/null
done
out=docs/results t=build/results
mkdir -p "$out" "$t"
# One eval per set: the first seed's full model is the --model row, every other run a --compare.
compare=()
for v in "${variants[@]}"; do for s in "${seeds[@]}"; do
  [ "$v-s$s" = "full-s${seeds[0]}" ] && continue
  compare+=(--compare "$v seed $s=$runs/$v-s$s.safetensors")
done; done
tables=()
for set in heldout builtin real; do
  case $set in
    heldout) dir=$heldout title="Held-out generated set ($heldout_count scenes, seeds $heldout_seed+)" ;;
    builtin) dir=scenes/builtin title="The six built-in scenes" ;;
    real) dir=$real title="Real recordings ($(ls "$real"/*.gwscene.json | wc -l) scenes of ../shared/data: nuScenes, Waymo, CommonRoad NGSIM)" ;;
  esac
  "$gwdebug" eval "$dir" --model "$runs/full-s${seeds[0]}.safetensors" "${compare[@]}" --jobs 2 --quiet \
    --csv "$out/seeds_$set.csv" > /dev/null
  PYTHONPATH=python /usr/bin/python3 -m graphworld.seed_table "$out/seeds_$set.csv" \
    --title "$title" --model-row "full seed ${seeds[0]}" > "$t/seeds_$set.md"
  tables+=("$t/seeds_$set.md")
done
# What the models do inside, on the held-out set (the PyTorch reference; the C++ head matches it).
stats_args=()
for v in "${variants[@]}"; do for s in "${seeds[@]}"; do stats_args+=("$v seed $s=$runs/$v-s$s.safetensors"); done; done
PYTHONPATH=python /usr/bin/python3 -m graphworld.model_stats --table "$heldout" "${stats_args[@]}" \
  --json "$out/model_stats_heldout.json" > "$t/stats.md"
PYTHONPATH=python /usr/bin/python3 -m graphworld.model_stats --table "$real" \
  "full seed ${seeds[0]}=$runs/full-s${seeds[0]}.safetensors" "full seed ${seeds[1]}=$runs/full-s${seeds[1]}.safetensors" \
  --json "$out/model_stats_real.json" > "$t/stats_real.md"
"$gwdebug" eval "$heldout" --model "$full" --grid "tau=10,20,30,40 K=4,8,16" --horizons 2,4,6 \
  --jobs 2 --quiet --csv "$out/neighbours_heldout.csv" \
  --title "Neighbour selection at inference (held-out set, radius strategy)" --markdown "$t/neighbours.md" > /dev/null
"$gwdebug" eval "$heldout" --model "$full" --grid "K=4,8 static=keep,ignore min_score=0,0.5" --horizons 2,4,6 \
  --jobs 2 --quiet --csv "$out/static_heldout.csv" \
  --title "Clutter at inference (held-out set, tau 30 m): ignore-static leaves cones, barriers and other objects out of ECIG, min_score detections scoring below it" \
  --markdown "$t/static.md" > /dev/null
"$gwdebug" eval "$heldout" --model "$full" --grid "S=1,2,4 solver=euler,heun" --horizons 2,4,6 \
  --jobs 1 --quiet --csv "$out/flow_steps_heldout.csv" \
  --title "Flow steps and solver (held-out set; replan time: one thread, median per frame)" --markdown "$t/flow.md" > /dev/null
{
  echo "<!-- tables:begin (tools/make-results.sh writes everything up to tables:end) -->"
  echo
  echo "Generated $(date -u +%Y-%m-%d) by \`tools/make-results.sh\` on $(nproc) cores."
  for f in "${tables[@]}"; do echo; cat "$f"; done
  echo; echo "**Inside the models (held-out set)**"; echo; cat "$t/stats.md"
  echo; echo "**Inside the full model (real recordings)**"; echo; cat "$t/stats_real.md"
  for f in neighbours static flow; do echo; cat "$t/$f.md"; done
  echo
  echo "<!-- tables:end -->"
} > "$t/tables.md"
/usr/bin/python3 - "$t/tables.md" docs/results.md <<'PY'
import re, sys
tables = open(sys.argv[1]).read()
doc = open(sys.argv[2]).read()
new, n = re.subn(r"<!-- tables:begin.*?<!-- tables:end -->\n", lambda m: tables, doc, flags=re.S)
if n != 1:
    sys.exit(f"error: {sys.argv[2]}: expected one tables:begin/tables:end block, found {n}")
open(sys.argv[2], "w").write(new)
PY
echo "updated docs/results.md and $out/*.csv"
