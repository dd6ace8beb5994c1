#!/usr/bin/env bash
# docs/cli.md's GNU parallel example, as written (with this build's gwdebug and the small model):
# four shards at once, merged, equal to one run. Skipped (77) without GNU parallel.
#   check_gnu_parallel.sh GWDEBUG OUT_DIR SCENES MODEL
set -euo pipefail
gwdebug=$1 out=$2 scenes=$3 model=$4
command -v parallel > /dev/null || { echo "skipped: GNU parallel is not installed"; exit 77; }
rm -rf "$out" && mkdir -p "$out"
cd "$out"
export PATH="$(dirname "$gwdebug"):$PATH"
grid="tau=6,12 K=1,3"
parallel -q gwdebug eval "$scenes" --model "$model" --grid "$grid" --quiet \
  --shard {}/4 --resume out/shard-{} ::: 1 2 3 4 > /dev/null 2>&1
gwdebug eval merge out/shard-1 out/shard-2 out/shard-3 out/shard-4 --csv out/table.csv > /dev/null
gwdebug eval "$scenes" --model "$model" --grid "$grid" --quiet --csv single.csv > /dev/null
if ! diff <(cut -d, -f1-17,19- single.csv) <(cut -d, -f1-17,19- out/table.csv); then
  echo "error: the merged table of 4 GNU parallel shards differs from one run's"
  exit 1
fi
echo "GNU parallel: 4 shards merged = one run ($(($(wc -l < single.csv) - 1)) rows)"
