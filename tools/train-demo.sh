#!/usr/bin/env bash
# Generates the training corpus and trains the demo model (and, with --all, the two module
# ablations), writing assets/models/graphworld-demo*.safetensors. About 8.5 minutes per model on
# 2 cores. Usage: tools/train-demo.sh [--all] [--count N] [--seed S]
set -euo pipefail
cd "$(dirname "$0")/.."
count=400 corpus_seed=1000 train_seed=7 variants=(full)
while [ $# -gt 0 ]; do
  case "$1" in
    --all) variants=(full no_ecig no_wscp) ;;
    --count) count="$2"; shift ;;
    --seed) train_seed="$2"; shift ;;
    *) echo "error: unknown option $1 (expected --all, --count N, --seed S)" >&2; exit 2 ;;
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
for v in "${variants[@]}"; do
  out=assets/models/graphworld-demo.safetensors
  [ "$v" = full ] || out=assets/models/graphworld-demo-$v.safetensors
  echo "== training $v -> $out"
  PYTHONPATH=python /usr/bin/python3 -m graphworld.train --corpus "$corpus" --out "$out" \
    --variant "$v" --seed "$train_seed" \
    --corpus-info "gwdebug generate corpus --count $count --seed $corpus_seed"
done
