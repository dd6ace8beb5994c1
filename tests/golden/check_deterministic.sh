#!/usr/bin/env bash
# The same snapshot twice must give identical PNG bytes.
#   check_deterministic.sh GWDEBUG OUT_DIR GWDEBUG_ARGS...
set -eu
gwdebug=$1 out=$2
shift 2
mkdir -p "$out"
"$gwdebug" "$@" --snapshot "$out/first.png"
"$gwdebug" "$@" --snapshot "$out/second.png"
cmp "$out/first.png" "$out/second.png"
echo "identical"
