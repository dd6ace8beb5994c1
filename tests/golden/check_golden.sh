#!/usr/bin/env bash
# Renders a snapshot and compares it with its golden picture.
#   check_golden.sh GWDEBUG GOLDEN_DIR OUT_DIR NAME GWDEBUG_ARGS...
# A missing golden fails with the candidate written to OUT_DIR/NAME.png. With GW_UPDATE_GOLDENS=1
# the candidate replaces the golden instead (tools/update-goldens.sh).
set -u
gwdebug=$1 golden_dir=$2 out_dir=$3 name=$4
shift 4
mkdir -p "$out_dir"
out="$out_dir/$name.png"
golden="$golden_dir/$name.png"
if [ "${GW_UPDATE_GOLDENS:-0}" = 1 ]; then
  "$gwdebug" "$@" --snapshot "$out" || exit $?
  cp "$out" "$golden"
  echo "updated $golden"
  exit 0
fi
"$gwdebug" "$@" --snapshot "$out" --compare "$golden"
