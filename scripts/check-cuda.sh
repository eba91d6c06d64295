#!/usr/bin/env bash
# Compiles the code glint means to run on a GPU (tests/cuda/device_code_check.cu calls all of it
# from a kernel) for a CUDA target: compile only, nothing runs. Skips, saying so, where nvcc is
# not installed; CI runs it through scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
nvcc=$(command -v nvcc || true)
[ -z "$nvcc" ] && [ -x /usr/local/cuda/bin/nvcc ] && nvcc=/usr/local/cuda/bin/nvcc
if [ -z "$nvcc" ]; then
    echo "check-cuda: nvcc not found; skipping the device-code compile check"
    exit 0
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# glm's defaulted constructors carry __host__ __device__, which nvcc warns about (20012); its
# constexpr helpers (std::min, std::max on floats) need --expt-relaxed-constexpr in device code.
"$nvcc" -std=c++20 -arch="${GLINT_CUDA_ARCH:-sm_80}" --expt-relaxed-constexpr \
    -diag-suppress 20012 -Werror all-warnings -DGLM_ENABLE_EXPERIMENTAL -Isrc \
    -c tests/cuda/device_code_check.cu -o "$out/device_code_check.o"
echo "check-cuda: device code compiles with $("$nvcc" --version | tail -1)"
