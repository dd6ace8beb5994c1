#!/usr/bin/env bash
# Installs what the project needs, builds everything and runs every test: first a Release build,
# then the same C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (assertions
# on, -O1), then the fuzz targets (clang, libFuzzer) for a bounded time. Compilation goes through ccache (its cache in the user's home survives between runs);
# reference fixtures are cached likewise (tests/model/cached_fixture.sh).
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
stamp "Release tests"
ctest --test-dir build -j"$jobs" --output-on-failure

stamp "ASan + UBSan build"
cmake -S . -B build-asan $(generator build-asan) -DCMAKE_BUILD_TYPE=Debug -DGW_SANITIZE=ON -DGW_BUILD_TESTS=ON
cmake --build build-asan -j"$jobs"
stamp "ASan + UBSan tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -j"$jobs" --output-on-failure

# The readers of user files under libFuzzer (clang): the kept corpus replayed, then
# GW_FUZZ_SECONDS (default 10) of fuzzing per target, two at a time (tests/fuzz/CMakeLists.txt).
stamp "fuzz build"
cmake -S . -B build-fuzz $(generator build-fuzz) -DCMAKE_CXX_COMPILER=clang++-14 -DGW_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=Debug -DGW_FUZZ_SECONDS="${GW_FUZZ_SECONDS:-10}"
cmake --build build-fuzz -j"$jobs"
stamp "fuzz tests"
ctest --test-dir build-fuzz -j"$jobs" --output-on-failure
stamp "done"
