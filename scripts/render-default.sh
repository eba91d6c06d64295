#!/usr/bin/env bash
# Installs the dependencies, builds Release and renders the built-in default scene to
# default.png (or the path given). The README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
build/release/src/glint render -o "${1:-default.png}"
