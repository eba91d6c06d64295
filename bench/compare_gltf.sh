#!/usr/bin/env bash
# glint's path tracer against Blender Cycles on Khronos glTF samples lit by scenes/sky.hdr alone
# (Blender's bundled glTF importer; Principled BSDF on the Cycles side, the glTF BRDF on glint's),
# same pinhole camera, one-pixel box filter, no denoising, no adaptive sampling, no clamping,
# maximum depth 8. See bench/README.md, "compare_gltf.sh".
#
#   bench/compare_gltf.sh [--blender BLENDER] [--rounds R] [--spp N] [--reference-spp M]
#                         [--work DIR]
#
# 1. Converged images: each renderer renders every model with M samples per pixel; relMSE of
#    glint's against Cycles' and both means per channel, over the image and over the object
#    (pixels where the two renders differ from the bare environment's).
# 2. Equal time on the textured Duck: in R alternating rounds, N and 4 samples per pixel on 2
#    threads; time per sample (time(N) − time(4)) / (N − 4), so start-up is not counted; relMSE
#    against the renderer's own reference (its own noise removed: measured / (1 + N/M)) scaled
#    to 10 s, as compare_path.sh does for the Cornell box.
set -euo pipefail
blender=blender
rounds=3 spp=64 reference_spp=1024 work=/tmp/glint-gltf-compare
while [[ $# -gt 0 ]]; do
    case $1 in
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
build=${GLINT_BUILD:-$root/build/bench}  # a build with GLINT_BUILD_BENCH=ON
glint=$build/src/glint
compare=$build/bench/image_compare
samples=$(cd "$root/../shared/assets/gltf/khronos-sample-models" && pwd)
sky=$root/scenes/sky.hdr
width=240 height=180 depth=8
mkdir -p "$work"

# name | model | eye | target | vertical fov
models=(
    "Duck|Duck/glTF/Duck.gltf|2.0,1.6,2.6|0.13,0.85,0|35"
    "CesiumMilkTruck|CesiumMilkTruck/glTF/CesiumMilkTruck.gltf|5.5,3.2,5.0|0,1.0,0|40"
    "BoxWithSpaces|Box With Spaces/glTF/Box With Spaces.gltf|3.0,2.4,3.6|0,0,0|40"
    "MetalRoughSpheres|MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf|0.00278,0.00274,0.0125|0.00278,0.00274,0|35"
)

# render RENDERER MODEL EYE TARGET FOV SPP OUT.exr [SEED]: prints wall seconds
render() {
    local who=$1 model=$2 eye=$3 target=$4 fov=$5 n=$6 out=$7 seed=${8:-1} start end
    start=$(date +%s.%N)
    case $who in
        glint) "$glint" render "$model" --env "$sky" --integrator path --max-depth $depth \
                   --width $width --height $height --eye "$eye" --look-at "$target" --up 0,1,0 \
                   --fov "$fov" --spp "$n" --threads 2 --seed "$seed" --quiet -o "$out" ;;
        cycles) "$blender" -b --factory-startup -P "$here/anchors/gltf_cycles.py" -- "$model" \
                    "$sky" "$out" $width $height "$n" 2 $depth "$seed" "$eye" "$target" "$fov" \
                    > /dev/null 2>&1 ;;
    esac
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

echo "## Converged ($reference_spp spp, ${width}x$height, 2 threads)"
echo
echo "| model | relMSE glint vs Cycles | image mean glint | image mean Cycles | object mean glint | object mean Cycles | object glint / Cycles |"
echo "|---|---|---|---|---|---|---|"
for entry in "${models[@]}"; do
    IFS='|' read -r name model eye target fov <<< "$entry"
    for who in glint cycles; do
        [[ -f $work/$name-$who.exr ]] ||
            render $who "$samples/$model" "$eye" "$target" "$fov" "$reference_spp" "$work/$name-$who.exr" > /dev/null
    done
    # The bare environment through the same camera: an empty scene in glint.
    [[ -f $work/$name-sky.exr ]] ||
        "$glint" render "$root/bench/anchors/empty.json" --env "$sky" --integrator path --spp 1 \
            --width $width --height $height --eye "$eye" --look-at "$target" --up 0,1,0 \
            --fov "$fov" --quiet -o "$work/$name-sky.exr"
    whole=$("$compare" "$work/$name-glint.exr" "$work/$name-cycles.exr")
    object=$("$compare" "$work/$name-glint.exr" "$work/$name-cycles.exr" --mask-differs-from "$work/$name-sky.exr")
    echo "$whole" | awk -v n="$name" -v o="$object" '
        { split(o, b, " ");
          printf "| %s | %.4f | %.4f %.4f %.4f | %.4f %.4f %.4f | %.4f %.4f %.4f | %.4f %.4f %.4f | %.3f %.3f %.3f |\n",
                 n, $2, $4, $5, $6, $8, $9, $10, b[4], b[5], b[6], b[8], b[9], b[10],
                 b[4] / b[8], b[5] / b[9], b[6] / b[10] }'
done

echo
echo "## Equal time on Duck ($spp spp against $reference_spp, 2 threads)"
IFS='|' read -r name model eye target fov <<< "${models[0]}"
declare -A results
for ((round = 1; round <= rounds; ++round)); do
    for who in glint cycles; do
        t_small=$(render $who "$samples/$model" "$eye" "$target" "$fov" 4 "$work/$who-small.exr")
        t_large=$(render $who "$samples/$model" "$eye" "$target" "$fov" "$spp" "$work/$who-$spp.exr" $((10 + round)))
        per_sample=$(awk -v a="$t_small" -v b="$t_large" -v n="$spp" 'BEGIN { printf "%.5f", (b - a) / (n - 4) }')
        measured=$("$compare" "$work/$who-$spp.exr" "$work/$name-$who.exr" | awk '{ print $2 }')
        at_10s=$(awk -v m="$measured" -v n="$spp" -v ref="$reference_spp" -v t="$per_sample" \
            'BEGIN { printf "%.6g", m / (1 + n / ref) * n * t / 10 }')
        echo "round $round, $who: $per_sample s per spp, relMSE($spp spp) $measured, at 10 s $at_10s"
        results[$who]+="$at_10s $per_sample"$'\n'
    done
done
echo
echo "| renderer | s per spp (median) | relMSE at 10 s (median) | glint's error / its error |"
echo "|---|---|---|---|"
glint_error=$(printf '%s' "${results[glint]}" | awk 'NF { print $1 }' | median)
for who in glint cycles; do
    error=$(printf '%s' "${results[$who]}" | awk 'NF { print $1 }' | median)
    seconds=$(printf '%s' "${results[$who]}" | awk 'NF { print $2 }' | median)
    echo "| $who | $seconds | $error | $(awk -v g="$glint_error" -v e="$error" 'BEGIN { printf "%.2f", g / e }') |"
done
