#!/usr/bin/env bash
# Installs what the project needs, builds everything and runs every test: first a Release build
# (GCC), then the C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (clang,
# assertions on, -O1), in the same tree as the libFuzzer targets, which run for a bounded time.
# Compilation goes through ccache (its cache in the user's home survives between runs); reference
# fixtures are cached likewise (tests/model/cached_fixture.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
./tools/install-deps.sh
jobs="$(nproc)"
start=$(date +%s)
stamp() { echo "== $1 ($(($(date +%s) - start)) s)"; }
# Ninja for a new build tree (an existing one keeps the generator it was made with).
generator() { [ -f "$1/CMakeCache.txt" ] || echo "-GNinja"; }

stamp "Release build"
cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release -DGW_BUILD_TESTS=ON
cmake --build build -j"$jobs"

# The sanitizer tree (clang; the fuzz targets too: the core library carries libFuzzer's coverage
# hooks there, so no second tree compiles it) builds beside the Release tests, at a lower
# priority: those leave part of the machine idle (they wait for windows, planners and Python) and
# wait for states, never for time, so a busy machine slows them without failing them.
stamp "Release tests, the ASan + UBSan tree building beside them"
mkdir -p build-sanitize
gen_sanitize=$(generator build-sanitize)
setsid bash -c "nice -n 10 cmake -S . -B build-sanitize $gen_sanitize \
    -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug -DGW_SANITIZE=ON -DGW_BUILD_TESTS=ON \
    -DGW_FUZZ_SECONDS=${GW_FUZZ_SECONDS:-4} && nice -n 10 cmake --build build-sanitize -j$jobs" \
  > build-sanitize/build.log 2>&1 &
sanitize_build=$!
trap 'kill -TERM -- "-$sanitize_build" 2>/dev/null || true' EXIT
ctest --test-dir build -j"$jobs" --output-on-failure

stamp "ASan + UBSan build, finishing"
if ! wait "$sanitize_build"; then
  tail -n 80 build-sanitize/build.log
  echo "error: the sanitizer build failed (build-sanitize/build.log)"
  exit 1
fi
trap - EXIT
stamp "ASan + UBSan tests, and each fuzz target for GW_FUZZ_SECONDS (default 4)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize -j"$jobs" --output-on-failure
stamp "done"
