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
    # The Release build also builds the benchmarks, so that a change cannot leave them broken.
    bench=OFF
    [ "$preset" = release ] && bench=ON
    cmake --preset "$preset" -DGLINT_BUILD_BENCH=$bench >/dev/null
    cmake --build --preset "$preset" -j "$jobs"
    echo "== $preset: test"
    ctest --preset "$preset" -j "$jobs"
    # The installed package: the example built against it alone (docs/api.md). An `if`, not
    # `&&`: a false test would be the loop's, and so the script's, exit status.
    if [ "$preset" = release ]; then bash scripts/check-install.sh build/release; fi
done
