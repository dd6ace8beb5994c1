#!/usr/bin/env bash
# Wall time of a whole headless snapshot (process start-up, scene and model loading, EGL, warm-up
# frames, PNG writing): median of N runs.
#   tools/bench-snapshot.sh [N] [gwdebug options...]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-9}
shift || true
args=("$@")
if [ ${#args[@]} -eq 0 ]; then
  args=(scenes/builtin/urban_stop_and_go.gwscene.json --model tests/fixtures/head_small/weights.safetensors)
fi
out=$(mktemp -d)
times=()
for _ in $(seq "$n"); do
  start=$(date +%s.%N)
  ./build/app/gwdebug "${args[@]}" --snapshot "$out/s.png" >/dev/null
  end=$(date +%s.%N)
  times+=("$(echo "$end - $start" | bc -l)")
done
printf '%s\n' "${times[@]}" | sort -n | awk -v n="$n" '{a[NR]=$1} END {
  printf "snapshot 1600x900: median %.3f s, min %.3f s, max %.3f s over %d runs\n", a[int((n+1)/2)], a[1], a[n], n }'
rm -rf "$out"
