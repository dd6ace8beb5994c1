#!/usr/bin/env bash
# out_of_memory.sh GWDEBUG DIR SCENE: with the address space capped, a large scene, tensor file
# and weight file must each fail with a line naming the file (it used to be "error: std::bad_alloc").
# The inputs are sparse files, so they take no disk space. Not for sanitizer builds (ASan reserves
# terabytes of address space, which the cap forbids).
set -u
gwdebug=$1 dir=$2 scene=$3
expect="$(dirname "$0")/expect.sh"
rm -rf "$dir" && mkdir -p "$dir"
truncate -s 240M "$dir/big.gwscene.json" "$dir/big.safetensors"
fail=0
(
  ulimit -v 250000
  "$expect" 1 "big.gwscene.json: not enough memory to read it" "$gwdebug" info "$dir/big.gwscene.json" || exit 1
  "$expect" 1 "big.safetensors: not enough memory to read it" \
    "$gwdebug" eval --model "$dir/big.safetensors" "$scene" || exit 1
) || fail=1
rm -f "$dir/big.gwscene.json" "$dir/big.safetensors"
exit $fail
