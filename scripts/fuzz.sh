#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) and runs each for SECONDS (default 600)
# over its findings (tests/data/fuzz/<target>/, read only) and seeds from ../shared/assets, the
# scenes and generated levels and checkpoints.
#   scripts/fuzz.sh [SECONDS] [gltf|obj|ply|pbrt|json_scene|level|checkpoint ...]
#   scripts/fuzz.sh --smoke    each target for 60 s: the CI fuzz smoke (skipped without libFuzzer)
# A finding stops the run with a non-zero status and lands in build/fuzz/artifacts/; copy it into
# tests/data/fuzz/<target>/, where the regression test replays it for good, then fix it.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" = --smoke ]; then
    shift
    if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, long) { return 0; }' |
        clang++ -x c++ -fsanitize=fuzzer - -o /tmp/glint-fuzz-probe.$$ 2>/dev/null; then
        echo "fuzz smoke skipped: clang's libFuzzer runtime is not installed"
        exit 0
    fi
    rm -f /tmp/glint-fuzz-probe.$$
    set -- 60 "$@"
fi
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(gltf obj ply pbrt json_scene level checkpoint)
assets=../shared/assets

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

work=build/fuzz
glint=$work/src/glint
mkdir -p "$work/artifacts"
seed_files() {  # seed_files TARGET PATTERN...: matching assets and scenes, named by their hash
    local dir="$work/corpus-$1"
    shift
    for pattern in "$@"; do
        find "$assets" scenes -type f -name "$pattern" -size -1024k -print0 2>/dev/null |
            while IFS= read -r -d '' f; do cp "$f" "$dir/$(sha1sum "$f" | cut -c1-16)"; done
    done
}

for target in "${targets[@]}"; do
    corpus=$work/corpus-$target
    mkdir -p "$corpus" "tests/data/fuzz/$target"
    max_len=1048576
    case "$target" in
        gltf) seed_files gltf '*.gltf' '*.glb' ;;
        obj) seed_files obj '*.obj' ;;
        ply) seed_files ply '*.ply' ;;
        pbrt) seed_files pbrt '*.pbrt' ;;
        json_scene) seed_files json_scene '*.json' ;;
        level)
            max_len=131072
            for rooms in 1 2 3 5; do
                "$glint" gen-level --rooms $rooms --seed $rooms -o "$corpus/rooms-$rooms.json" >/dev/null
            done
            cp scenes/door-ajar.json "$corpus/" ;;
        checkpoint)
            max_len=4096
            # A real checkpoint of a 4 x 3 render: the header as glint writes it.
            "$glint" render --integrator path --width 4 --height 3 --spp 2 --quiet \
                --checkpoint-every 0 -o "$work/seed.pfm"
            cp "$work/seed.pfm.checkpoint" "$corpus/seed.checkpoint" ;;
        *) echo "unknown fuzz target '$target'" >&2; exit 2 ;;
    esac
    echo "== fuzzing $target for ${seconds}s"
    "$work/fuzz/${target}_fuzzer" "$corpus" "tests/data/fuzz/$target" \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=$max_len \
        -artifact_prefix="$work/artifacts/$target-" -print_final_stats=1 2>&1 |
        grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)|NEW_FUNC|# Uses: |recommended dictionary'

done
