#!/usr/bin/env bash
# One case of the golden suite, as ctest runs it: gwdebug check SUITE --case NAME. With
# GW_UPDATE_GOLDENS=1 the candidate replaces the golden instead (tools/update-goldens.sh).
#   check_case.sh GWDEBUG SUITE NAME OUT_DIR [--var NAME=VALUE]...
set -u
gwdebug=$1 suite=$2 name=$3 out=$4
shift 4
update=()
[ "${GW_UPDATE_GOLDENS:-0}" = 1 ] && update=(--update)
exec "$gwdebug" check "$suite" --case "$name" --out "$out" "${update[@]}" "$@"
