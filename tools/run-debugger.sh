#!/usr/bin/env bash
# Installs what gwdebug needs, builds it (Release) and opens a built-in scene.
# Usage: tools/run-debugger.sh [SCENE] [gwdebug options...]
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install-deps.sh --run
generator=()
[ -f build/CMakeCache.txt ] || generator=(-G Ninja)  # as tools/test-all.sh, which shares build/
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DGW_BUILD_TESTS=OFF > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" --target gwdebug >> build.log 2>&1 || { tail -50 build.log; exit 1; }
scene="${1:-scenes/builtin/highway_cut_in.gwscene.json}"
[ $# -gt 0 ] && shift
exec ./build/app/gwdebug "$scene" "$@"
