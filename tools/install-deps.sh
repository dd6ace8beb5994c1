#!/usr/bin/env bash
# Installs every Debian package gwdebug needs to build, test and run. Idempotent.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config clang-format
  libimgui-dev libglfw3-dev libegl-dev libgl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libeigen3-dev libassimp-dev libtinyxml2-dev libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libstb-dev libcli11-dev
  xvfb xauth xdotool
  python3-torch python3-numpy libopenblas0-pthread
  clang-14 libclang-rt-14-dev libomp-14-dev
  slurm-wlm munge parallel
)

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
