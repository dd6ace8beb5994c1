#!/usr/bin/env bash
# Rewrites every golden picture in tests/golden from the current build. Look at the changed
# pictures (git diff --stat tests/golden, then open them) before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target gwdebug
GW_UPDATE_GOLDENS=1 ctest --test-dir build -L golden -j"$(nproc)" --output-on-failure
