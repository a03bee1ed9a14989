#!/usr/bin/env bash
# CI fuzzing stage: configures build/fuzz with clang (libFuzzer + ASan + UBSan), builds only the fuzz
# targets and the libraries they link (-j2), and runs each target for 20 s (packaging/fuzz/run-fuzz.sh).
# DELTAPICK_WERROR is off for the libraries (kept warning-free under gcc); the fuzz targets themselves
# build with -Werror. Exit code: non-zero on a configure or build failure or a crash.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${DELTAPICK_FUZZ_BUILD_DIR:-$src/build/fuzz}
seconds=${DELTAPICK_FUZZ_SECONDS:-20}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
CC=clang CXX=clang++ cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DDELTAPICK_FUZZ=ON -DDELTAPICK_BUILD_GUI=OFF -DDELTAPICK_WERROR=OFF -DDELTAPICK_TEST_AREAS=fuzz
cmake --build "$build" -j2 --target deltapick_fuzz_targets
"$src/packaging/fuzz/run-fuzz.sh" "$build" "$seconds"
