#!/usr/bin/env bash
# Generates the training corpus once, featurises it once (graphworld.train caches the arrays), and
# trains the demo model: by default the full model with seed 7 into
# assets/models/graphworld-demo.safetensors. With --all, every module configuration (full, no_ecig,
# no_wscp, neither) with every seed of --seeds into assets/models/runs/VARIANT-sSEED.safetensors,
# two trainings at a time on one thread each (about 10 minutes per pair on 2 cores, 40 for all eight; the budget is
# 30 minutes per model); the full model of the first seed is also copied to the default path.
# Usage: tools/train-demo.sh [--all] [--seeds "7 8"] [--count N] [--jobs J] [-- TRAIN_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
count=400 corpus_seed=1000 seeds="7" variants=(full) jobs=2 extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --all) variants=(full no_ecig no_wscp neither); seeds="7 8" ;;
    --seeds) seeds="$2"; shift ;;
    --count) count="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "error: unknown option $1 (expected --all, --seeds \"S ...\", --count N, --jobs J, -- TRAIN_ARGS)" >&2; exit 2 ;;
  esac
  shift
done
gwdebug=build/app/gwdebug
[ -x "$gwdebug" ] || { echo "error: $gwdebug not built (cmake --build build --target gwdebug)" >&2; exit 1; }
corpus=build/corpus-$corpus_seed-$count
if [ ! -f "$corpus/.complete" ]; then
  rm -rf "$corpus" && mkdir -p "$corpus"
  "$gwdebug" generate corpus -o "$corpus" --count "$count" --seed "$corpus_seed"
  touch "$corpus/.complete"
fi
mkdir -p assets/models/runs build/train-logs
runs=()
for s in $seeds; do for v in "${variants[@]}"; do runs+=("$v:$s"); done; done
train_one() {  # VARIANT SEED OUT
  PYTHONPATH=python /usr/bin/python3 -m graphworld.train --corpus "$corpus" --out "$3" \
    --variant "$1" --seed "$2" --threads 1 \
    --corpus-info "gwdebug generate corpus --count $count --seed $corpus_seed" "${extra[@]}" \
    > "build/train-logs/$1-s$2.log" 2>&1
}
# Featurise once, so that the parallel runs read the cache rather than race to write it.
PYTHONPATH=python /usr/bin/python3 -m graphworld.train --corpus "$corpus" --out /dev/null \
  --featurise-only "${extra[@]}"
start=$(date +%s) finished=0 total=${#runs[@]}
echo "training $total model(s), $jobs at a time, one thread each; logs in build/train-logs/"
i=0
while [ $i -lt $total ]; do
  pids=() names=()
  for ((j = 0; j < jobs && i < total; j++, i++)); do
    v=${runs[$i]%%:*} s=${runs[$i]##*:}
    out=assets/models/runs/$v-s$s.safetensors
    [ "${#runs[@]}" -eq 1 ] && out=assets/models/graphworld-demo.safetensors
    train_one "$v" "$s" "$out" &
    pids+=($!) names+=("$v-s$s")
  done
  for k in "${!pids[@]}"; do
    wait "${pids[$k]}" || { echo "error: ${names[$k]} failed (build/train-logs/${names[$k]}.log)" >&2; exit 1; }
    finished=$((finished + 1))
  done
  el=$(( $(date +%s) - start ))
  left=$(( el * (total - finished) / finished ))
  echo "  ${names[*]} done: $finished of $total after $((el / 60)) min, about $((left / 60)) min left"
done
if [ "${#runs[@]}" -gt 1 ]; then
  first_seed=${seeds%% *}
  cp "assets/models/runs/full-s$first_seed.safetensors" assets/models/graphworld-demo.safetensors
  echo "copied full-s$first_seed to assets/models/graphworld-demo.safetensors (the debugger's default)"
fi
