#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) and runs each for SECONDS (default 600)
# with a seed corpus taken from ../shared/assets. Not part of CI.
#   scripts/fuzz.sh [SECONDS] [gltf|obj|json_scene ...]
# Findings land in build/fuzz/artifacts/; every crash or hang becomes a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(gltf obj json_scene)
assets=../shared/assets

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

work=build/fuzz
mkdir -p "$work/artifacts"
seed() {  # seed NAME PATTERN...: copy matching assets into the corpus folder (names hashed)
    local dir="$work/corpus-$1"; shift
    mkdir -p "$dir"
    for pattern in "$@"; do
        find "$assets" scenes -type f -name "$pattern" -size -1024k -print0 |
            while IFS= read -r -d '' f; do cp "$f" "$dir/$(sha1sum "$f" | cut -c1-16)"; done
    done
}

for target in "${targets[@]}"; do
    case "$target" in
        gltf) seed gltf '*.gltf' '*.glb' ;;
        obj) seed obj '*.obj' ;;
        json_scene) seed json_scene '*.json' ;;
        *) echo "unknown fuzz target '$target'" >&2; exit 2 ;;
    esac
    echo "== fuzzing $target for ${seconds}s"
    "$work/fuzz/${target}_fuzzer" "$work/corpus-$target" -max_total_time="$seconds" -timeout=10 \
        -rss_limit_mb=4096 -max_len=1048576 -artifact_prefix="$work/artifacts/$target-" -print_final_stats=1
done
