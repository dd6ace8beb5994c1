#!/usr/bin/env bash
# simulate_run.sh GWDEBUG DIR SCENE: a closed-loop run of the in-process model written as a scene
# is the same file twice (deterministic), opens with `info`, and is not replaced without --force.
set -u
gwdebug=$1 dir=$2 scene=$3
expect="$(dirname "$0")/expect.sh"
rm -rf "$dir" && mkdir -p "$dir"
fail=0
for run in a b; do
  "$expect" 0 "wrote +$dir/$run.gwscene.json" "$gwdebug" simulate "$scene" --quiet --reactive \
    --out "$dir/$run.gwscene.json" || fail=1
done
same_json() { diff <(grep -v '"tensors"' "$1") <(grep -v '"tensors"' "$2") > /dev/null; }
same_json "$dir/a.gwscene.json" "$dir/b.gwscene.json" || { echo "two runs differ (JSON)"; fail=1; }
cmp "$dir/a.gwscene.safetensors" "$dir/b.gwscene.safetensors" || { echo "two runs differ (plans)"; fail=1; }
"$expect" 0 "frames +[0-9]+ at 0.500 s" "$gwdebug" info "$dir/a.gwscene.json" || fail=1
"$expect" 2 "already exists \\(pass --force to replace it\\)" "$gwdebug" simulate "$scene" --quiet \
  --out "$dir/a.gwscene.json" || fail=1
same_json "$dir/a.gwscene.json" "$dir/b.gwscene.json" || { echo "the file was replaced"; fail=1; }
exit $fail
