#!/usr/bin/env bash
# fifo_inputs.sh GWDEBUG DIR SCENE WEIGHTS: a FIFO given as a scene, as --model, inside a folder
# given to eval, and as an import input must each fail at once with one line naming it (a plain
# open of a FIFO nobody writes to blocks for ever; expect.sh's timeout turns that into a failure).
set -u
gwdebug=$1 dir=$2 scene=$3 weights=$4
expect="$(dirname "$0")/expect.sh"
rm -rf "$dir" && mkdir -p "$dir/folder"
mkfifo "$dir/pipe.gwscene.json" "$dir/pipe.safetensors" "$dir/folder/pipe.gwscene.json" "$dir/pipe.xml"
fail=0
GW_EXPECT_TIMEOUT=20 "$expect" 1 "pipe.gwscene.json: expected a regular file, found a FIFO" \
  "$gwdebug" info "$dir/pipe.gwscene.json" || fail=1
GW_EXPECT_TIMEOUT=20 "$expect" 1 "pipe.safetensors: expected a regular file, found a FIFO" \
  "$gwdebug" eval --model "$dir/pipe.safetensors" "$scene" || fail=1
GW_EXPECT_TIMEOUT=20 "$expect" 1 "folder/pipe.gwscene.json: expected a regular file, found a FIFO" \
  "$gwdebug" eval --model "$weights" "$dir/folder" || fail=1
GW_EXPECT_TIMEOUT=20 "$expect" 1 "pipe.xml: expected a regular file, found a FIFO" \
  "$gwdebug" import "$dir/pipe.xml" -o "$dir/out" || fail=1
exit $fail
