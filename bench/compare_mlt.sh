#!/usr/bin/env bash
# Metropolis light transport against path tracing at equal time, on the door-ajar scene
# (scenes/door-ajar.json, where light reaches the camera's room only through a gap) and on the
# Cornell box; then radiosity on the Cornell box: solve time and error against the path-traced
# reference as the patches get smaller. See bench/README.md.
#
#   bench/compare_mlt.sh [--rounds R] [--seconds T] [--work DIR]
#
# Each scene gets two path-traced references (seeds 1 and 2); half their relMSE to each other
# is a reference's own noise, subtracted from every measured relMSE. In each of R rounds (a new
# seed each), path and mlt are each given about T seconds on 2 threads — the sample and mutation
# counts come from a short calibration render — and their relMSE is scaled to exactly T
# (error × time / T: Monte Carlo error falls as 1/time). The table gives medians.
set -euo pipefail
rounds=3 seconds=20 work=/tmp/glint-mlt-compare
while [[ $# -gt 0 ]]; do
    case $1 in
        --rounds) rounds=$2; shift 2 ;;
        --seconds) seconds=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        *) echo "unknown option $1" >&2; exit 2 ;;
    esac
done
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
glint=$root/build/bench/src/glint
compare=$root/build/bench/bench/image_compare
obj=$root/../shared/scenes/cornell-box/cornell-box.obj
mkdir -p "$work"

declare -A scene_args reference_spp
scene_args[door]="$root/scenes/door-ajar.json --width 160 --height 120"
reference_spp[door]=4096
scene_args[cornell]="$obj --eye 278,273,-800 --look-at 278,273,0 --up 0,1,0 --fov 39.3077 --width 128 --height 128 --max-depth 64"
reference_spp[cornell]=2048

# run SCENE OUT.exr ARGS...: renders on 2 threads, prints wall seconds
run() {
    local scene=$1 out=$2 start end
    shift 2
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    "$glint" render ${scene_args[$scene]} --threads 2 --quiet -o "$out" "$@"
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
relmse() { "$compare" "$1" "$2" | awk '{ print $2 }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

declare -A reference_noise
for scene in door cornell; do
    for seed in 1 2; do
        ref=$work/$scene-reference-$seed.exr
        [[ -f $ref ]] || echo "reference: $scene, path, ${reference_spp[$scene]} spp, seed $seed" \
            "($(run $scene "$ref" --integrator path --spp "${reference_spp[$scene]}" --seed $seed) s)"
    done
    between=$(relmse "$work/$scene-reference-2.exr" "$work/$scene-reference-1.exr")
    reference_noise[$scene]=$(awk -v m="$between" 'BEGIN { printf "%.6g", m / 2 }')
    echo "$scene: the references' relMSE to each other $between, a reference's own noise ${reference_noise[$scene]}"
done

declare -A errors
for scene in door cornell; do
    reference=$work/$scene-reference-1.exr
    for integrator in path mlt; do
        t16=$(run $scene "$work/calibrate.exr" --integrator $integrator --spp 16 --seed 99)
        count=$(awk -v t="$t16" -v T="$seconds" 'BEGIN { n = int(16 * T / t); print n < 1 ? 1 : n }')
        for ((round = 1; round <= rounds; ++round)); do
            out=$work/$scene-$integrator-$round.exr
            t=$(run $scene "$out" --integrator $integrator --spp "$count" --seed $((100 + round)))
            measured=$(relmse "$out" "$reference")
            at_t=$(awk -v m="$measured" -v n="${reference_noise[$scene]}" -v t="$t" -v T="$seconds" \
                'BEGIN { e = m - n; printf "%.6g", (e > 0 ? e : 0) * t / T }')
            echo "$scene, $integrator, round $round: $count per pixel in $t s, relMSE $measured, at $seconds s $at_t"
            errors[$scene,$integrator]+="$at_t"$'\n'
        done
    done
done

echo
echo "| scene | relMSE of path at ${seconds} s | relMSE of mlt at ${seconds} s | mlt / path |"
echo "|---|---|---|---|"
for scene in door cornell; do
    p=$(printf '%s' "${errors[$scene,path]}" | awk 'NF' | median)
    m=$(printf '%s' "${errors[$scene,mlt]}" | awk 'NF' | median)
    echo "| $scene | $p | $m | $(awk -v p="$p" -v m="$m" 'BEGIN { printf "%.2f", m / p }') |"
done

echo
echo "| patch size | patches | shots | solve (s) | whole render (s) | relMSE vs path |"
echo "|---|---|---|---|---|---|"
for size in 140 100 70 46 33 23; do
    out=$work/radiosity-$size.exr
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    report=$("$glint" render ${scene_args[cornell]} --threads 2 -o "$out" --integrator radiosity \
        --radiosity-view raycast --spp 16 --patch-size $size 2>&1 | grep '^radiosity:')
    end=$(date +%s.%N)
    patches=$(sed -E 's/radiosity: ([0-9]+) patches.*/\1/' <<< "$report")
    shots=$(sed -E 's/.*, ([0-9]+) shots.*/\1/' <<< "$report")
    solve=$(sed -E 's/.*, ([0-9.]+) s$/\1/' <<< "$report")
    whole=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
    measured=$(relmse "$out" "$work/cornell-reference-1.exr")
    error=$(awk -v m="$measured" -v n="${reference_noise[cornell]}" 'BEGIN { printf "%.5f", m - n }')
    echo "| $size | $patches | $shots | $solve | $whole | $error |"
done
