#!/usr/bin/env bash
# Writes a reference fixture once per version of its inputs and links it into the build tree.
#   cached_fixture.sh LINK PYTHON_DIR -- PYTHON -m graphworld.make_fixture ARGS...
# The command runs with `--out DIR` appended. DIR sits in a cache keyed by the contents of every
# .py file under PYTHON_DIR, of each argument that names a file, and of the other arguments, so a
# fresh build tree (or the other of CI's two builds) reuses the fixture until python/ changes.
# Cache: $GW_FIXTURE_CACHE, else ${XDG_CACHE_HOME:-$HOME/.cache}/gwdebug/fixtures; entries unused
# for 14 days are removed.
set -euo pipefail
link=$1 python_dir=$2
shift 2
[ "$1" = "--" ] && shift
cache=${GW_FIXTURE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/gwdebug/fixtures}
mkdir -p "$cache"

key=$({
  find "$python_dir" -name '*.py' -type f | LC_ALL=C sort | xargs sha256sum | cut -d' ' -f1
  for arg in "$@"; do
    # A clone elsewhere has other absolute paths (PYTHONPATH=...): the key must not see them.
    if [ -f "$arg" ]; then sha256sum < "$arg" | cut -d' ' -f1; else printf '%s\n' "${arg//$python_dir/PYTHON_DIR}"; fi
  done
} | sha256sum | cut -c1-24)
entry="$cache/$key"

if [ -f "$entry/.complete" ]; then
  touch "$entry/.complete"
  echo "fixture cached: $entry"
else
  tmp=$(mktemp -d "$cache/.writing-XXXXXX")
  trap 'rm -rf "$tmp"' EXIT
  "$@" --out "$tmp"
  touch "$tmp/.complete"
  # Another run may have finished the same entry meanwhile; either copy is the same fixture.
  mv -T "$tmp" "$entry" 2>/dev/null || rm -rf "$tmp"
  trap - EXIT
  echo "fixture written: $entry"
fi
# Prune: entries unused for 14 days, and half-written ones a killed run left a day ago.
find "$cache" -mindepth 2 -maxdepth 2 -name .complete -mtime +14 -printf '%h\0' |
  xargs -0 -r rm -rf
find "$cache" -mindepth 1 -maxdepth 1 -name '.writing-*' -mtime +1 -exec rm -rf {} + || true
mkdir -p "$(dirname "$link")"
ln -sfn "$entry" "$link"
