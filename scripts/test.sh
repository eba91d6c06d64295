#!/usr/bin/env bash
# Builds glint and runs the whole test suite: the Release build, then the same suite under
# AddressSanitizer + UndefinedBehaviorSanitizer. The README's second command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check-cuda.sh
jobs=$(nproc)
for preset in release asan; do
    echo "== $preset: build"
    cmake --preset "$preset" >/dev/null
    cmake --build --preset "$preset" -j "$jobs"
    echo "== $preset: test"
    ctest --preset "$preset" -j "$jobs"
done
