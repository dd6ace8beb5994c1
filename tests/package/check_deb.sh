#!/usr/bin/env bash
# The Debian package of this build, unpacked and run from another folder with no source tree.
#   check_deb.sh BUILD_DIR SCRATCH
# Builds the .deb (cpack), unpacks it with dpkg-deb -x into SCRATCH/root, then from / runs the
# unpacked gwdebug: --version must name the unpacked data folder, and a snapshot of an installed
# built-in scene with the installed demo model must be written. As root, `dpkg --dry-run -i`
# also checks that every dependency the package declares is a Debian package this machine has.
set -euo pipefail
build=$1
scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch" > "$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/gwdebug_*.deb)
dpkg-deb -x "$deb" "$scratch/root"
prefix="$scratch/root/usr"
cd /
version=$("$prefix/bin/gwdebug" --version)
echo "$version"
grep -qx "data: $prefix/share/gwdebug" <<<"$version" ||
  { echo "error: the unpacked gwdebug does not find its data under $prefix/share/gwdebug"; exit 1; }
grep -q "^gwdebug [0-9.]* (git " <<<"$version" || { echo "error: no version and commit"; exit 1; }
"$prefix/bin/gwdebug" "$prefix/share/gwdebug/scenes/builtin/highway_cut_in.gwscene.json" \
  --frame 20 --size 640x360 --snapshot "$scratch/shot.png"
[ -s "$scratch/shot.png" ] || { echo "error: no snapshot written"; exit 1; }
"$prefix/bin/gwdebug" info "$prefix/share/gwdebug/assets/models/graphworld-demo.safetensors" \
  > /dev/null
if [ "$(id -u)" -eq 0 ]; then
  dpkg --dry-run -i "$deb"
else
  echo "not root: dpkg --dry-run -i skipped"
fi
echo "the unpacked package runs from /: version, data folder, snapshot"
