#!/usr/bin/env bash
# Installs the Debian packages gwdebug needs. Idempotent.
#   tools/install-deps.sh         everything: build, run and every test (tools/test-all.sh)
#   tools/install-deps.sh --run   only what building gwdebug and opening its window need
set -euo pipefail

run_packages=(
  build-essential cmake ninja-build ccache pkg-config
  libimgui-dev libglfw3-dev libegl-dev libgl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libeigen3-dev libassimp-dev libtinyxml2-dev nlohmann-json3-dev libstb-dev libcli11-dev libboost-dev
  python3 python3-numpy python3-shapely
)
test_packages=(
  clang-format dpkg-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool
  python3-torch libopenblas0-pthread python3-flake8 python3-venv python3-pip
  python3-scipy
  clang-14 libclang-rt-14-dev libomp-14-dev
  slurm-wlm munge parallel stress-ng
)

case "${1:-}" in
  --run) packages=("${run_packages[@]}") ;;
  "") packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *) echo "usage: tools/install-deps.sh [--run]" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
