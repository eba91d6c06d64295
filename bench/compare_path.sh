#!/usr/bin/env bash
# glint's path tracer against Blender Cycles and pbrt-v4 on the Cornell box at 512×512, with
# matching settings (pinhole camera, Lambertian materials, one-sided area light, one-pixel box
# filter, no denoising, no adaptive sampling, no clamping, maximum depth 5). See bench/README.md.
#
#   bench/compare_path.sh [--pbrt PBRT] [--blender BLENDER] [--rounds R] [--spp N]
#                         [--reference-spp M] [--work DIR]
#
# Each renderer renders its own reference with M samples per pixel (2 threads, seed 1), then, in R
# alternating rounds, N samples per pixel on 1 and on 2 threads; a round's time per sample is
# (time(N) − time(4)) / (N − 4), so start-up (Blender's is seconds) is not counted. The error at
# equal time T is relMSE(N)·t(N)/T with t(N) = N·(time per sample): Monte Carlo error falls as
# 1/time, so this compares the renderers' efficiency. relMSE is measured against the renderer's
# own reference, whose own noise (M/N times smaller) is removed: relMSE = measured/(1 + N/M).
set -euo pipefail
pbrt=${PBRT:-/tmp/pbrt-v4/build/pbrt}
blender=blender
rounds=3 spp=64 reference_spp=1024 work=/tmp/glint-path-compare
while [[ $# -gt 0 ]]; do
    case $1 in
        --pbrt) pbrt=$2; shift 2 ;;
        --blender) blender=$2; shift 2 ;;
        --rounds) rounds=$2; shift 2 ;;
        --spp) spp=$2; shift 2 ;;
        --reference-spp) reference_spp=$2; shift 2 ;;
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
python3 "$here/anchors/cornell_to_pbrt.py" "$obj" "$work/cornell.pbrt" --max-depth 5

# render RENDERER SPP THREADS OUT.exr [SEED]: prints wall seconds
render() {
    local who=$1 n=$2 threads=$3 out=$4 seed=${5:-1} start end
    start=$(date +%s.%N)
    case $who in
        glint | glint-bvh)
            local accel=embree
            [[ $who == glint-bvh ]] && accel=bvh
            "$glint" render "$obj" --integrator path --max-depth 5 --width 512 --height 512 \
                --eye 278,273,-800 --look-at 278,273,0 --up 0,1,0 --fov 39.3077 --accel $accel \
                --spp "$n" --threads "$threads" --seed "$seed" --quiet -o "$out" ;;
        pbrt) "$pbrt" --quiet --spp "$n" --nthreads "$threads" --seed "$seed" --outfile "$out" \
                  "$work/cornell.pbrt" > /dev/null ;;
        cycles) "$blender" -b --factory-startup -P "$here/anchors/cornell_cycles.py" -- \
                    "$obj" "$out" "$n" "$threads" 5 "$seed" > /dev/null 2>&1 ;;
    esac
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

# glint-bvh is glint with its own BVH as the ray accelerator (--accel bvh) instead of the default
# Embree; it shares glint's reference (the accelerators find the same hits).
renderers=(glint glint-bvh pbrt cycles)
for who in "${renderers[@]}"; do
    if [[ $who == glint-bvh ]]; then
        ln -sf "$work/glint-reference.exr" "$work/$who-reference.exr"
    elif [[ ! -f $work/$who-reference.exr ]]; then
        echo "reference: $who, $reference_spp spp ($(render "$who" "$reference_spp" 2 "$work/$who-reference.exr") s)"
    fi
    "$compare" "$work/$who-reference.exr" "$work/glint-reference.exr" | sed "s/^/  $who vs glint reference: /"
done

declare -A results
for ((round = 1; round <= rounds; ++round)); do
    for threads in 1 2; do
        for who in "${renderers[@]}"; do
            t_small=$(render "$who" 4 "$threads" "$work/$who-small.exr")
            # A new seed per round and thread count: relMSE varies between renders too.
            t_large=$(render "$who" "$spp" "$threads" "$work/$who-$spp.exr" $((10 * round + threads)))
            per_sample=$(awk -v a="$t_small" -v b="$t_large" -v n="$spp" 'BEGIN { printf "%.5f", (b - a) / (n - 4) }')
            measured=$("$compare" "$work/$who-$spp.exr" "$work/$who-reference.exr" | awk '{ print $2 }')
            # relMSE at equal time: relMSE(N) · N · (seconds per sample) / 10 s
            at_10s=$(awk -v m="$measured" -v n="$spp" -v ref="$reference_spp" -v t="$per_sample" \
                'BEGIN { printf "%.6g", m / (1 + n / ref) * n * t / 10 }')
            echo "round $round, $threads thread(s), $who: $per_sample s per spp, relMSE($spp spp) $measured, at 10 s $at_10s"
            results[$who,$threads]+="$at_10s $per_sample"$'\n'
        done
    done
done
echo
echo "| renderer | threads | s per spp (512², median) | relMSE at 10 s (median) | glint's error / its error |"
echo "|---|---|---|---|---|"
for threads in 1 2; do
    glint_error=$(printf '%s' "${results[glint,$threads]}" | awk 'NF { print $1 }' | median)
    for who in "${renderers[@]}"; do
        error=$(printf '%s' "${results[$who,$threads]}" | awk 'NF { print $1 }' | median)
        seconds=$(printf '%s' "${results[$who,$threads]}" | awk 'NF { print $2 }' | median)
        ratio=$(awk -v g="$glint_error" -v e="$error" 'BEGIN { printf "%.2f", g / e }')
        echo "| $who | $threads | $seconds | $error | $ratio |"
    done
done
