#!/usr/bin/env bash
# Proves that a parameter changes the picture: the snapshot must NOT match another test's golden,
# even at a tenth of a percent of pixels (a snapshot repeats its golden to the pixel, so any such
# difference is the parameter's doing).
#   check_differs.sh GWDEBUG GOLDEN_DIR OUT_DIR NAME BASE GWDEBUG_ARGS...
set -u
gwdebug=$1 golden_dir=$2 out_dir=$3 name=$4 base=$5
shift 5
mkdir -p "$out_dir"
golden="$golden_dir/$base.png"
if [ ! -f "$golden" ]; then
  echo "error: no golden $golden to differ from"
  exit 1
fi
out="$out_dir/${name}_vs_$base.png"
output=$("$gwdebug" "$@" --snapshot "$out" --compare "$golden" --threshold 0.001 2>&1)
rc=$?
echo "$output"
if [ $rc -eq 3 ] && grep -q "does not match" <<<"$output"; then
  echo "ok: $name differs from $base, as it must"
  exit 0
fi
echo "error: $name was expected to differ from $base (exit $rc)"
exit 1
